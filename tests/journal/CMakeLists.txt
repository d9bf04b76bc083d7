# The offboard journal: hal/fs on real files, the record codec, the journal
# with torn tails, corruption, failed appends and a SIGKILLed writer.
nbvscout_test(journal_unit_tests
  SOURCES append_file_test.cpp journal_record_test.cpp journal_test.cpp
  DEPS nbvscout_journal
  LABELS unit journal)
