# The test list: name and labels. Add a line per new tests/test_*.cpp.
