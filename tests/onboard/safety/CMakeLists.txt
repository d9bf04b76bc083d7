# onboard/safety: the protective stop's field on hand-made scans.
nbvscout_test(test_safety SOURCES protective_field_test.cpp DEPS nbvscout_safety LABELS unit onboard)
