# fis: terms, variables, the rule table, Mamdani inference and the centroid.
stepfis_add_library(stepfis_fis SOURCES
  term.cpp
  variable.cpp
  rule_table.cpp
  centroid.cpp
  evaluator.cpp
  validation.cpp
  paper_model.cpp
)
