// fxrt compile (internal): the user's source lines as they appear in the glslang unit.
//
// The unit carries `#line N "file"` directives, so a compiler message names (file, line);
// the message's column is found in that line's text (the contract keeps columns). Lines
// that precede the first `#line` belong to text fxrt generated.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fxrt::detail {

class SourceLines {
public:
    explicit SourceLines(std::string_view unit);
    // The texts the unit holds for `line` of `file` (the user's first, then lines fxrt generated
    // for it, e.g. a pass's entry-point wrapper), or nullptr when unknown.
    const std::vector<std::string>* find(const std::string& file, uint32_t line) const;

private:
    std::map<std::pair<std::string, uint32_t>, std::vector<std::string>> m_lines;
};

}  // namespace fxrt::detail
