#pragma once
// Intel Open Image Denoise (the denoiser the paper used, supplement section 3) as an optional
// alternative to the built-in filter: its "RT" filter on the HDR beauty with the same albedo and
// normal buffers (MODEL.md section 4: zero albedo and level-set normals on the glow). Compiled in
// when CMake is configured with GLOW_WITH_OIDN=ON and finds the library (GLOW_HAVE_OIDN);
// Debian 12 does not package it, so the default build has only the built-in filter.
#include "render/denoiser.h"

namespace glow {

bool openImageDenoiseAvailable();
// Throws GlowError saying how to get Open Image Denoise when `kind` asks for it and this build
// has none: what rejects such a preset before it is rendered.
void requireDenoiser(DenoiserKind kind);

// Throws GlowError when this build has no Open Image Denoise (saying how to get it), or when
// the library reports an error; non-finite input values are passed to it as zero.
DenoisedImage denoiseWithOpenImageDenoise(const DenoiserInput& input);

}  // namespace glow
