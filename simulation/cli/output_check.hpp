#pragma once
// Output paths checked before the first mission, so a sweep of thousands of missions does not
// end with "cannot write X or Y" after all of them ran. Each names the option, the path and
// the system's reason. A file that did not exist is left empty (the command writes it later).

#include <stdexcept>
#include <string>

namespace fidseek::sim::cli {

// An output that cannot be written: exit 5, as fidseek's run-log folder (firmware/README.md).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `path` can be opened for writing (created if missing, never truncated here). Throws
// OutputError "--csv out/x.csv: cannot write: No such file or directory".
void check_output_file(const std::string& path, const char* option);

// `path` is a folder this user can write into (created, with its parents, if missing).
void check_output_folder(const std::string& path, const char* option);

}  // namespace fidseek::sim::cli
