// fxrt core: what a command may write to.
//
// Outputs never destroy inputs: a command refuses to write a file that is the same file as
// one it read (an effect, an include, a texture, a manifest, compared with
// std::filesystem::equivalent, so links and `..` spellings are caught), and never replaces
// something that is not a regular file (a FIFO, a device such as /dev/null, a folder or a
// symlink: writing goes to a temporary file that is renamed over the target, which would
// turn any of them into a plain file).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fxrt {

// Why `path` must not be written, or nullopt when it may (it may not exist yet).
std::optional<std::string> outputRefusal(const std::string& path, const std::vector<std::string>& inputs = {});

}  // namespace fxrt
