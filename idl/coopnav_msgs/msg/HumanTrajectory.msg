# The trajectory the robot predicts for, and proposes to, one person.
uint64 human_id
TrajectoryPoint[] points
