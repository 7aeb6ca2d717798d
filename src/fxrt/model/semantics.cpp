#include "fxrt/model/semantics.h"

#include <cctype>

namespace fxrt {

std::string normalizeSemantic(std::string_view semantic) {
    std::string s(semantic);
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (std::string_view modifier : {"_CENTROID", "_SAMPLE"})
        if (s.size() > modifier.size() && s.compare(s.size() - modifier.size(), modifier.size(), modifier) == 0)
            s.resize(s.size() - modifier.size());
    if (s.empty() || !std::isdigit(static_cast<unsigned char>(s.back()))) s += '0';
    return s;
}

std::string streamSemantic(std::string_view semantic) {
    std::string s = normalizeSemantic(semantic);
    if (s.rfind("SV_", 0) == 0) s.erase(0, 3);
    return s;
}

}  // namespace fxrt
