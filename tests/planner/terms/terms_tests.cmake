# Tests of the cost terms and the social geometry: one file per term (hand-computed values, zero
# when satisfied, analytic Jacobian against central differences over >= 1000 random states).
