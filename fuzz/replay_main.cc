// Replays fuzz inputs through a harness without libFuzzer: the normal (gcc) build links every
// harness with this main, and ctest runs it over fuzz/corpus/<harness>/ and
// fuzz/regressions/<harness>/. A crash, sanitizer report or uncaught exception fails the test;
// so does a missing or empty corpus directory (a replay over nothing would prove nothing), and
// so does an input that takes longer than kMaxSecondsPerInput (libFuzzer's timeouts are kept as
// regressions too: a 1 kB file that makes a reader work for seconds is a denial of service).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace {
// Every kept input runs in milliseconds; this leaves room for a loaded machine and sanitizers.
constexpr double kMaxSecondsPerInput = 5.0;
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR [REGRESSIONS_DIR...]\n", argv[0]);
    return 2;
  }
  if (LLVMFuzzerInitialize != nullptr) LLVMFuzzerInitialize(&argc, &argv);
  size_t total = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path dir(argv[i]);
    if (!std::filesystem::is_directory(dir)) {
      // The first directory is the corpus and must exist; regression directories are optional
      // until the harness has had a crash.
      if (i == 1) {
        std::fprintf(stderr, "corpus directory %s does not exist\n", argv[i]);
        return 1;
      }
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
      std::fprintf(stderr, "replaying %s (%zu bytes)\n", file.c_str(), bytes.size());
      const auto start = std::chrono::steady_clock::now();
      LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
      const double took_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (took_s > kMaxSecondsPerInput) {
        std::fprintf(stderr, "%s took %.1f s (limit %.0f s)\n", file.c_str(), took_s,
                     kMaxSecondsPerInput);
        return 1;
      }
      ++total;
    }
    if (i == 1 && files.empty()) {
      std::fprintf(stderr, "corpus directory %s is empty\n", argv[i]);
      return 1;
    }
  }
  std::fprintf(stderr, "replayed %zu inputs without a crash\n", total);
  return 0;
}
