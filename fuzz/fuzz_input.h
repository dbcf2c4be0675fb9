// Helpers shared by the harnesses: splitting one fuzz input into records, and writing bytes to
// a per-process scratch file for the loaders that only read files.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

namespace coopnav::fuzz {

// Reads an input as a sequence of records [tag: 1 byte][length: 2 bytes LE][payload]. A record
// whose length runs past the end gets the remaining bytes, so every byte string is valid.
class RecordReader {
 public:
  RecordReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool Next(uint8_t* tag, std::span<const uint8_t>* payload) {
    if (pos_ >= size_) return false;
    *tag = data_[pos_++];
    size_t length = size_ - pos_;
    if (size_ - pos_ >= 2) {
      length = static_cast<size_t>(data_[pos_]) | (static_cast<size_t>(data_[pos_ + 1]) << 8);
      pos_ += 2;
      if (length > size_ - pos_) length = size_ - pos_;
    } else {
      pos_ = size_;
      length = 0;
    }
    *payload = std::span<const uint8_t>(data_ + pos_, length);
    pos_ += length;
    return true;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// A scratch directory of this process (removed at exit), for loaders that take a path.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("coopnav_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                      ("coopnav_fuzz_" + std::to_string(::getpid())),
                                  ec);
    });
    return d;
  }();
  return dir;
}

inline std::string WriteScratch(const std::string& name, std::span<const uint8_t> bytes) {
  const std::string path = (ScratchDir() / name).string();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();  // the harness's own environment is broken
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
  std::fclose(f);
  return path;
}

}  // namespace coopnav::fuzz
