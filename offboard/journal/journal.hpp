// Journal: the offboard NBV process's write-ahead log, so that a killed and
// restarted process rebuilds the same layout model and no acknowledged
// local model is lost. Every record is appended with hal/fs/AppendFile and
// made durable (fdatasync) before append() returns, so the base acks a
// model to the robot only once it is on disk (LinkServer::commit_models).
//
// open() replays the file with the record codec (journal_record.hpp). A
// crash can only tear the last record, so a bad record with nothing intact
// after it is a torn tail: it is truncated (and reported) and appending
// resumes after the intact records. A bad record followed by intact ones is
// damage in the middle (a flipped bit on disk): open() refuses, leaving the
// file untouched for a person to inspect, since truncating would throw away
// durable records. A record type this build does not know is refused too (a
// journal from a newer build). If an append fails part-way, the partial
// record is truncated away; if even that fails, the journal refuses every
// further append (failed()).
//
// Offboard code: it allocates and blocks on the disk. Memory: replay holds
// the whole file plus the replayed records (about twice the file); append
// holds one encoded record. open() is O(file); append() is O(payload) plus
// one fdatasync, about 5 ms on this machine's disk, so about 200 records/s
// one by one; append_all() shares the fdatasync (bench/journal_bench.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hal/fs/append_file.hpp"

namespace nbvscout::journal {

enum class RecordType : std::uint8_t { kLocalModel = 1, kSession = 2 };

struct Record {
  RecordType type;
  std::vector<std::uint8_t> payload;
};

struct ReplayReport {
  std::size_t records = 0;             // intact records replayed
  std::size_t bytes = 0;               // their bytes: the file's size after open()
  std::size_t dropped_tail_bytes = 0;  // torn tail truncated
  std::string tail_error;              // why the tail was dropped, with its offset; empty if none
};

class Journal {
 public:
  // Opens (creating if absent) the journal at `path`, reads every intact record into `replayed`,
  // truncates a torn/corrupt tail (reported in `report`), and positions for appending.
  static std::optional<Journal> open(const std::filesystem::path& path, std::vector<Record>& replayed,
                                     ReplayReport& report, std::string& error);
  // Appends one record and makes it durable (fdatasync) before returning.
  [[nodiscard]] bool append(RecordType type, std::span<const std::uint8_t> payload, std::string& error);
  // Group commit: appends all the records with one write and one fdatasync
  // (all or none of them are kept), for models that arrived together.
  [[nodiscard]] bool append_all(std::span<const Record> records, std::string& error);
  [[nodiscard]] std::uint64_t records_appended() const noexcept { return appended_; }
  // The file's size: the replayed bytes plus everything appended.
  [[nodiscard]] std::uint64_t bytes() const noexcept { return size_; }
  // An append failed and its partial record could not be removed.
  [[nodiscard]] bool failed() const noexcept { return failed_; }

 private:
  Journal(hal::fs::AppendFile file, std::uint64_t size) noexcept : file_(std::move(file)), size_(size) {}
  [[nodiscard]] bool write_scratch(std::size_t records, std::string& error);

  hal::fs::AppendFile file_;
  std::uint64_t size_ = 0;
  std::uint64_t appended_ = 0;
  bool failed_ = false;
  std::vector<std::uint8_t> scratch_;
};

[[nodiscard]] bool known_record_type(std::uint8_t type) noexcept;

}  // namespace nbvscout::journal
