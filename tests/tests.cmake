# The test list: name and labels. Add a line per new tests/test_*.cpp.
icr_test(test_furnace LABELS unit image)
