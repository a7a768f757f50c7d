// Streaming SHA-256 (FIPS 180-4), used to fingerprint event logs.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace swarm {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view data);
  std::array<std::uint8_t, 32> digest();  // finishes; call once
  std::string hex_digest();               // finishes; call once

 private:
  void compress(const std::uint8_t* block);

  std::uint32_t h_[8];
  std::uint8_t buffer_[64];
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

std::string sha256_hex(std::string_view data);

}  // namespace swarm
