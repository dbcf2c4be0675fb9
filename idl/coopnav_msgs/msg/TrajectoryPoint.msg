# One pose of a planned trajectory.
geometry_msgs/Pose2D pose
# Planned velocity at this pose, in the header's frame [m/s, rad/s].
geometry_msgs/Twist velocity
# Time of this pose after the plan's header stamp.
builtin_interfaces/Duration time_from_start
