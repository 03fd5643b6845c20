# doxygen check: see the Doxyfile beside this file
