# export: a model as a self-contained C99 header for firmware (stepfis export-c).
stepfis_add_library(stepfis_export SOURCES
  fnv1a.cpp
  c_text.cpp
  c_ranges.cpp
  accuracy.cpp
  exact_variant.cpp
  lut_nodes.cpp
  lut_variant.cpp
  q15_variant.cpp
  c_export.cpp
  PUBLIC stepfis_fis
  PRIVATE stepfis_io
)
