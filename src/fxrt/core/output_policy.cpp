#include "fxrt/core/output_policy.h"

#include <filesystem>

namespace fxrt {

std::optional<std::string> outputRefusal(const std::string& path, const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status link = fs::symlink_status(path, ec);
    if (ec || !fs::exists(link)) return std::nullopt;  // a new file
    if (fs::is_symlink(link)) return "'" + path + "' is a symbolic link; fxrt does not replace it (write to its target)";
    if (!fs::is_regular_file(link))
        return "'" + path + "' exists and is not a regular file (a folder, FIFO or device); fxrt does not replace it";
    for (const auto& input : inputs) {
        if (input.empty()) continue;
        std::error_code eq;
        if (fs::equivalent(path, input, eq) && !eq) return "'" + path + "' is an input of this command (" + input + ")";
    }
    return std::nullopt;
}

}  // namespace fxrt
