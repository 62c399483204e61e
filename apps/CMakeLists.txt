# The coopdyn command line is added here.
