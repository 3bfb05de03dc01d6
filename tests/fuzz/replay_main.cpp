// The replay driver of a fuzz target for the normal (gcc) builds: feeds every file named on the
// command line, or found in a named folder, to LLVMFuzzerTestOneInput once, in name order. A
// broken invariant aborts (the test fails); no input at all is a failure too, so a corpus that
// went missing cannot pass.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path(argv[i]);
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::directory_iterator(path)) {
        if (entry.is_regular_file()) {
          files.push_back(entry.path());
        }
      }
    } else if (std::filesystem::is_regular_file(path)) {
      files.push_back(path);
    } else {
      std::fprintf(stderr, "replay: %s is neither a file nor a folder\n", argv[i]);
      return 1;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "replay: no inputs\n");
    return 1;
  }
  for (const std::filesystem::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    // Through a stringstream: GCC 12 at -O3 flags istreambuf_iterator's inlined streambuf
    // pointers as a potential null dereference (a false positive, -Werror here).
    std::ostringstream text;
    text << in.rdbuf();
    const std::string contents = text.str();
    const std::vector<char> bytes(contents.begin(), contents.end());
    if (!in.good() && !in.eof()) {
      std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
      return 1;
    }
    // A copy of exactly the file's size, so ASan sees a read past the end as libFuzzer would.
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    static_cast<void>(LLVMFuzzerTestOneInput(data.data(), data.size()));
  }
  std::printf("replay: %zu inputs, every invariant held\n", files.size());
  return 0;
}
