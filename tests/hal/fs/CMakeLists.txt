# hal/fs on real files: the append-only durable file the journal writes.
nbvscout_test(hal_fs_unit_tests SOURCES append_file_test.cpp DEPS nbvscout_fs LABELS unit journal)
