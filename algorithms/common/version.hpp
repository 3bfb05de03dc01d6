#pragma once

namespace fidseek {

// "MAJOR.MINOR.PATCH" of this build, from the CMake project version.
const char* version_string();

}  // namespace fidseek
