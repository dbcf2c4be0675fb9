# All people a tracker (motion capture, laser leg tracker, camera) sees at one instant.
std_msgs/Header header
TrackedHuman[] humans
