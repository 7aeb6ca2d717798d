#include "fxrt/compile/source_lines.h"

#include <cstdint>
#include <cstdlib>

namespace fxrt::detail {

SourceLines::SourceLines(std::string_view unit) {
    std::string file;  // "" until the first #line: generated text
    uint32_t line = 1;
    size_t pos = 0;
    while (pos <= unit.size()) {
        size_t end = unit.find('\n', pos);
        if (end == std::string_view::npos) end = unit.size();
        std::string_view text = unit.substr(pos, end - pos);
        size_t k = text.find_first_not_of(" \t");
        size_t d = k == std::string_view::npos || text[k] != '#' ? std::string_view::npos : text.find_first_not_of(" \t", k + 1);
        if (d != std::string_view::npos && text.substr(d, 4) == "line" && d + 4 < text.size() &&
            (text[d + 4] == ' ' || text[d + 4] == '\t')) {
            // `#line N "file"`: the next line is line N of file.
            std::string tail(text.substr(d + 4));
            char* after = nullptr;
            unsigned long n = std::strtoul(tail.c_str(), &after, 10);
            std::string rest(after ? after : "");
            size_t q1 = rest.find('"');
            size_t q2 = q1 == std::string::npos ? std::string::npos : rest.find('"', q1 + 1);
            if (q2 != std::string::npos) file = rest.substr(q1 + 1, q2 - q1 - 1);
            line = static_cast<uint32_t>(n);
        } else {
            m_lines[{file, line}].emplace_back(text);
            ++line;
        }
        if (end == unit.size()) break;
        pos = end + 1;
    }
}

const std::vector<std::string>* SourceLines::find(const std::string& file, uint32_t line) const {
    auto it = m_lines.find({file, line});
    return it == m_lines.end() ? nullptr : &it->second;
}

}  // namespace fxrt::detail
