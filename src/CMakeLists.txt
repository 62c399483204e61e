# The compiled part of coopdyn (SUNDIALS CVODE integrator) is added here.
