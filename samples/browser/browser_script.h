// fxrt samples: the browser's scripted mode (`fxrt-browser --script FILE`), so tests and
// benchmarks can drive it without a person. One command a line; '#' starts a comment.
//
//   frames N                 draw N frames
//   screenshot PATH          the rendered image (no UI) as PNG
//   window-screenshot PATH   the whole window, panels included, as PNG
//   copy SRC DST             save SRC's bytes as DST the way most editors do (temp + rename)
//   write SRC DST            save SRC's bytes into DST in place (truncate, then write)
//   remove PATH              delete a file
//   wait-reload [MS]         wait (default 10000 ms) until the effect was rebuilt after the
//                            last edit, then draw a frame with whatever it gave
//   reload                   rebuild now (as the UI's reload button)
//   status PATH              JSON: reload state, diagnostics, GL object counts, timings
//   set NAME V...            set a parameter (kept across reloads); reset NAME
//   technique NAME           draw NAME (mesh samples); waits while a technique the last
//                            reload did not compile is compiled on demand
//   mapping paraboloid|cube|sphere | wireframe on|off | tessellation N
//   camera YAW_DEG PITCH_DEG DISTANCE
//   quit
// A malformed line is a Diagnostic at the script's file:line; the browser then exits 1.
#pragma once

#include <string>
#include <vector>

#include "fxrt/core/diagnostic.h"

namespace fxrt::samples {

enum class ScriptOp : uint8_t {
    Frames, Screenshot, WindowScreenshot, Copy, Write, Remove, WaitReload, Reload, Status,
    Set, Reset, Technique, Mapping, Wireframe, Tessellation, Camera, Quit
};

struct ScriptCommand {
    ScriptOp op = ScriptOp::Frames;
    std::vector<std::string> args;
    std::vector<float> numbers;
    SourceLocation location;
};

struct ScriptResult {
    std::vector<ScriptCommand> commands;
    Diagnostics diagnostics;
};

ScriptResult parseScript(const std::string& text, const std::string& path);
ScriptResult loadScriptFile(const std::string& path);

}  // namespace fxrt::samples
