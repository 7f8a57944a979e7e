// Runs a fuzz harness's LLVMFuzzerTestOneInput once on every file of the
// directories (or files) on the command line, in sorted order: the committed
// corpus and every crash fuzzing found become regression tests of the normal
// (gcc, ASan + UBSan) build, with no libFuzzer (ctest fuzz_replay_<harness>).
// Exit 0 when every input ran (a crash, an escaped exception or a sanitizer
// report ends the process first); 1 when an argument is missing or names no
// input at all, so an emptied corpus does not pass unnoticed.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " DIR_OR_FILE...\n";
    return 1;
  }
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const fs::directory_entry& e : fs::directory_iterator(p)) {
        if (e.is_regular_file()) inputs.push_back(e.path());
      }
    } else if (fs::is_regular_file(p)) {
      inputs.push_back(p);
    } else {
      std::cerr << argv[0] << ": " << p.string() << ": no such file or directory\n";
      return 1;
    }
  }
  if (inputs.empty()) {
    std::cerr << argv[0] << ": no input files\n";
    return 1;
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      std::cerr << argv[0] << ": " << p.string() << ": cannot open\n";
      return 1;
    }
    // A buffer of exactly the input's size, so that ASan sees a read past
    // its end as in libFuzzer's build.
    const std::vector<std::uint8_t> data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    LLVMFuzzerTestOneInput(data.data(), data.size());
  }
  std::cout << "replayed " << inputs.size() << " inputs\n";
  return 0;
}
