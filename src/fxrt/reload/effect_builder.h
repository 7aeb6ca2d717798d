// fxrt reload: the standard build a Reloader runs: load the effect file, compile it.
//
// loadEffectFile (parse/load_effect.h) reads through a RecordingFileSystem, so the
// returned dependencies are the effect, every include it read and every include path it
// probed, plus the texture files its textures name (a texture edit reloads the effect).
// A load or compile error is a failed build, and so is an effect with no technique (an
// in-place save caught between truncate and write looks like one); warnings (e.g. a
// technique that cannot run on GL) are passed along with a successful one.
#pragma once

#include "fxrt/compile/compiler.h"
#include "fxrt/parse/load_options.h"
#include "fxrt/reload/reloader.h"

namespace fxrt {

struct EffectBuildOptions {
    LoadOptions load;        // load.fileSystem, when set, is what is read (default: disk)
    CompileOptions compile;
};

BuildOutput buildEffect(const std::string& effectPath, const EffectBuildOptions& options = {});

// A BuildFunction for Reloader that calls buildEffect with these options.
BuildFunction makeEffectBuilder(EffectBuildOptions options = {});

}  // namespace fxrt
