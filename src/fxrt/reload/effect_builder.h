// fxrt reload: the standard build a Reloader runs: the pipeline's load and compile stages
// (pipeline/build_effect.h); the host's render thread runs createStage with the same options.
//
// The load stage reads through a RecordingFileSystem, so the
// returned dependencies are the effect, every include it read and every include path it
// probed, plus the texture files its textures name (a texture edit reloads the effect).
// A load or compile error is a failed build, and so is an effect with no technique (an
// in-place save caught between truncate and write looks like one); warnings (e.g. a
// technique that cannot run on GL) are passed along with a successful one.
#pragma once

#include "fxrt/pipeline/build_effect.h"
#include "fxrt/reload/reloader.h"

namespace fxrt {

// options.load.fileSystem, when set, is what is read (default: disk).
BuildOutput buildForReload(const std::string& effectPath, const BuildOptions& options = {});

// A BuildFunction for Reloader that calls buildForReload with these options.
BuildFunction makeEffectBuilder(BuildOptions options = {});

}  // namespace fxrt
