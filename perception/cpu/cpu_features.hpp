#pragma once

namespace talon::perception {

/// The x86 vector extensions the hand-vectorised loops here and in sim/ choose between at
/// run time (the build targets a baseline x86-64, so a binary runs on any machine). Each is
/// probed once; false on other architectures.
bool HasAvx2();
/// AVX-512 F and BW with VBMI's byte permutes: what every AVX-512 path in Talon needs.
bool HasAvx512Vbmi();

}  // namespace talon::perception
