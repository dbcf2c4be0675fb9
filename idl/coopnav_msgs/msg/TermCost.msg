# The cost one optimiser term contributed to the last optimisation (weight * squared error).
string name
float64 cost
