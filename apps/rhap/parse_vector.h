#pragma once
// Vectors on the command line.
#include <string>

#include "rhap/core/types.h"

namespace rhap::cli {

// "1, 2, 3" or "1 2 3" → vector; throws rhap::Error naming `what` on bad numbers.
VecX parse_vector(const std::string& text, const std::string& what);

}  // namespace rhap::cli
