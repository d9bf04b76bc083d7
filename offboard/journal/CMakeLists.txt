# The offboard NBV process's write-ahead journal: the record codec (pure)
# and the journal on an append-only file (hal/fs).
find_package(ZLIB REQUIRED)
nbvscout_library(nbvscout_journal SOURCES journal_record.cpp journal.cpp DEPS nbvscout_fs ZLIB::ZLIB)
