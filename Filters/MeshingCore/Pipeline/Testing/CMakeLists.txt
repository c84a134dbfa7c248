afm_add_gtest(afm_pipeline_tests
  SOURCES TestSolidNodeSharing.cxx TestVolumePipeline.cxx
  LIBS afm_pipeline afm_volume_testing)
