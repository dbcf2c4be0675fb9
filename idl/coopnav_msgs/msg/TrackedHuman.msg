# One tracked person, in the frame of the enclosing TrackedHumans header (normally "map").

# Stable while the person is tracked. An id seen again after its track was lost is a new person.
uint64 id
# Position and heading (yaw) of the person.
geometry_msgs/Pose pose
# Linear velocity in the header's frame [m/s]; angular.z is the yaw rate [rad/s].
geometry_msgs/Twist velocity
# Radius of the disc that represents the person [m].
float64 radius
# Tracker confidence in [0, 1].
float64 confidence
# Row-major covariance of (x, y, yaw) [m^2, rad^2]; all zero when unknown.
float64[9] covariance
