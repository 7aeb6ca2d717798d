// The include files and load options the .fx front-end fuzz targets share: a real include
// with a guard and a function-like macro, one found through an include folder, a -D define,
// and expansion limits below the defaults so a macro bomb costs milliseconds, not 0.3 s.
#pragma once

#include "fxrt/core/file_system.h"
#include "fxrt/parse/load_options.h"

namespace fxrt::fuzz {

inline void addFxIncludes(MemoryFileSystem& fs) {
    fs.set("fuzz/common.fxh", "#ifndef COMMON\n#define COMMON\nfloat4x4 WVP : WorldViewProjection;\n"
                              "#define SCALE(x) ((x) * 2)\n#endif\n");
    fs.set("fuzz/include/lib.fxh", "float LibValue = 1;\n");
}

inline LoadOptions fxLoadOptions(FileSystem& fs) {
    LoadOptions o;
    o.fileSystem = &fs;
    o.includeDirs = {"fuzz/include"};
    o.defines = {"FUZZ=1"};
    o.limits.maxMacroExpansionTokens = 1u << 14;
    o.limits.maxMacroExpansionWork = 1u << 16;
    return o;
}

}  // namespace fxrt::fuzz
