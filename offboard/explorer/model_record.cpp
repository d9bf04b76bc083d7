#include "offboard/explorer/model_record.hpp"

namespace nbvscout::explorer {

bool encode_model_record(std::uint64_t robot_boot_id, const link::LocalModel& model, std::vector<std::uint8_t>& out,
                         std::string& error) {
  out.assign(8 + link::max_local_model_bytes(), 0);
  for (std::size_t i = 0; i < 8; ++i) out[i] = static_cast<std::uint8_t>(robot_boot_id >> (8U * i));
  const link::EncodeResult r = link::encode_local_model(model, std::span<std::uint8_t>(out).subspan(8));
  if (r.status != link::CodecStatus::kOk) {
    error = "model " + std::to_string(model.model_seq) + ": " + std::string(link::describe(r.status));
    out.clear();
    return false;
  }
  out.resize(8 + r.size);
  return true;
}

bool decode_model_record(std::span<const std::uint8_t> bytes, std::uint64_t& robot_boot_id, link::LocalModel& model,
                         std::string& error) {
  if (bytes.size() < 8) {
    error = "model record shorter than its boot id";
    return false;
  }
  robot_boot_id = 0;
  for (std::size_t i = 0; i < 8; ++i) robot_boot_id |= static_cast<std::uint64_t>(bytes[i]) << (8U * i);
  const link::CodecStatus s = link::decode_local_model(bytes.subspan(8), model);
  if (s != link::CodecStatus::kOk) {
    error = "model record: " + std::string(link::describe(s));
    return false;
  }
  return true;
}

}  // namespace nbvscout::explorer
