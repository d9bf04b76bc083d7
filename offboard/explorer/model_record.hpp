// ModelRecord: the payload of the journal's kLocalModel records: the robot
// boot id the model was numbered under (u64, little-endian) followed by the
// LocalModel exactly as offboard_link encodes it on the wire
// (encode_local_model). The process handles the model decoded from these
// very bytes, live and on replay, so both see the same values.
//
// Memory: the caller's vector and LocalModel (4.6 KiB). O(model size).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "offboard_link/local_model.hpp"

namespace nbvscout::explorer {

// False (with `error`) if the model cannot be encoded.
[[nodiscard]] bool encode_model_record(std::uint64_t robot_boot_id, const link::LocalModel& model,
                                       std::vector<std::uint8_t>& out, std::string& error);
[[nodiscard]] bool decode_model_record(std::span<const std::uint8_t> bytes, std::uint64_t& robot_boot_id,
                                       link::LocalModel& model, std::string& error);

}  // namespace nbvscout::explorer
