#include "offboard/journal/journal.hpp"

#include <cerrno>
#include <cstring>

#include "hal/fs/read_whole_file.hpp"
#include "offboard/journal/journal_record.hpp"

namespace nbvscout::journal {

namespace {

// Every error names the journal's path once, first: "journal PATH: what".
std::string failure(const std::filesystem::path& path, std::string_view what) {
  return "journal " + path.string() + ": " + std::string(what);
}

std::string file_failure(const std::filesystem::path& path, hal::fs::FileStatus s, int error_number) {
  std::string what(hal::fs::describe(s));
  if (error_number != 0) {
    what += ": ";
    what += std::strerror(error_number);
  }
  return failure(path, what);
}

}  // namespace

bool known_record_type(std::uint8_t type) noexcept {
  return type == static_cast<std::uint8_t>(RecordType::kLocalModel) ||
         type == static_cast<std::uint8_t>(RecordType::kSession);
}

std::optional<Journal> Journal::open(const std::filesystem::path& path, std::vector<Record>& replayed,
                                     ReplayReport& report, std::string& error) {
  replayed.clear();
  report = ReplayReport{};
  hal::fs::AppendFile file;
  if (const hal::fs::FileStatus s = file.open(path); s != hal::fs::FileStatus::kOk) {
    error = file_failure(path, s, file.last_error());
    return std::nullopt;
  }
  std::vector<std::uint8_t> bytes;
  int read_errno = 0;
  if (const hal::fs::FileStatus s = hal::fs::read_whole_file(path, bytes, read_errno);
      s != hal::fs::FileStatus::kOk) {
    error = file_failure(path, s, read_errno);
    return std::nullopt;
  }
  std::vector<RawRecord> raw;
  const DecodeReport d = decode_records(bytes, raw);
  for (const RawRecord& r : raw) {
    if (!known_record_type(r.type)) {
      error = failure(path, "record at offset " + std::to_string(r.offset) + " has unknown type " +
                                std::to_string(r.type) + " (written by a newer build?); not opened");
      return std::nullopt;
    }
  }
  if (d.error != RecordError::kNone) {
    const std::size_t next = find_intact_record(bytes, d.error_offset + 1);
    if (next < bytes.size()) {
      error = failure(path, std::string(describe(d.error)) + " at offset " + std::to_string(d.error_offset) +
                                ", but an intact record follows at offset " + std::to_string(next) +
                                ": damage inside the journal, not a torn tail; not opened, nothing truncated");
      return std::nullopt;
    }
    if (const hal::fs::FileStatus s = file.truncate(d.intact_bytes); s != hal::fs::FileStatus::kOk) {
      error = file_failure(path, s, file.last_error());
      return std::nullopt;
    }
    report.dropped_tail_bytes = bytes.size() - d.intact_bytes;
    report.tail_error = std::string(describe(d.error)) + " at offset " + std::to_string(d.error_offset);
  }
  replayed.reserve(raw.size());
  for (const RawRecord& r : raw) {
    replayed.push_back(Record{static_cast<RecordType>(r.type), std::vector<std::uint8_t>(r.payload.begin(), r.payload.end())});
  }
  report.records = raw.size();
  report.bytes = d.intact_bytes;
  return Journal(std::move(file), d.intact_bytes);
}

bool Journal::append(RecordType type, std::span<const std::uint8_t> payload, std::string& error) {
  if (failed_) {
    error = failure(file_.path(), "an earlier append failed and could not be undone");
    return false;
  }
  scratch_.clear();
  if (!encode_record(static_cast<std::uint8_t>(type), payload, scratch_)) {
    error = failure(file_.path(), "record payload of " + std::to_string(payload.size()) + " bytes is over 16 MiB");
    return false;
  }
  return write_scratch(1, error);
}

bool Journal::append_all(std::span<const Record> records, std::string& error) {
  if (failed_) {
    error = failure(file_.path(), "an earlier append failed and could not be undone");
    return false;
  }
  scratch_.clear();
  for (const Record& r : records) {
    if (!encode_record(static_cast<std::uint8_t>(r.type), r.payload, scratch_)) {
      error = failure(file_.path(), "record payload of " + std::to_string(r.payload.size()) + " bytes is over 16 MiB");
      return false;
    }
  }
  if (records.empty()) return true;
  return write_scratch(records.size(), error);
}

bool Journal::write_scratch(std::size_t records, std::string& error) {
  const hal::fs::FileStatus s = file_.append(scratch_);
  if (s != hal::fs::FileStatus::kOk) {
    error = file_failure(file_.path(), s, file_.last_error());
    // Remove whatever part of the record reached the file, so the next
    // append does not follow a torn record.
    if (file_.truncate(size_) != hal::fs::FileStatus::kOk) failed_ = true;
    return false;
  }
  size_ += scratch_.size();
  appended_ += records;
  return true;
}

}  // namespace nbvscout::journal
