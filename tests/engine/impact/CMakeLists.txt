# The impact classifiers of section 4.6.2 (Table 4.4, Table 4.5, Figure 4.14).
ridescope_gtest(test_engine_impact_classifiers SANITIZE
  SOURCES test_decision_tree.cpp test_cross_validation.cpp test_classifiers.cpp
  LIBS ridescope::engine ${RIDESCOPE_LIBSVM})
# predict() allocates nothing: the binary counts every operator new.
ridescope_gtest(test_engine_impact_no_allocation SANITIZE SOURCES test_no_allocation.cpp LIBS ridescope::engine)
