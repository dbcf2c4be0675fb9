# The result of one cooperative planning cycle: the robot's trajectory, the trajectory proposed
# to each nearby person, and what each cost term contributed.
std_msgs/Header header
TrajectoryPoint[] robot
HumanTrajectory[] humans
TermCost[] costs
