# The offboard journal: the record codec, the journal with torn tails,
# corruption, failed appends and a SIGKILLed writer (its file is hal/fs's,
# tested in tests/hal/fs).
nbvscout_test(journal_unit_tests
  SOURCES journal_record_test.cpp journal_test.cpp
  DEPS nbvscout_journal
  LABELS unit journal)
