#pragma once
// A sinusoid's frequency and amplitude from the Hann-windowed spectrum between bins.
// Grandke's interpolation (T. Grandke, "Interpolation algorithms for discrete Fourier
// transforms of weighted signals", IEEE Trans. Instrum. Meas. 32 (1983) 350-355): for a
// tone at bin kp + d (|d| <= 0.5), the Hann window's spectrum W(d) = sinc(d)/(1 - d^2) gives
// for the ratio a = |X(kp+1)|/|X(kp)| (larger neighbour on the right) d = (2a - 1)/(a + 1),
// and the amplitude |X(kp)|/W(d). Exact for a pure tone far from DC, up to the leakage of
// the mirror image; a chirp within the window reads slightly low.
#include <cstddef>

namespace rotorsim {

struct SpectralPeak {
  double frequency = 0.0;  // [Hz]
  double amplitude = 0.0;  // same unit as the spectrum
  std::size_t bin = 0;     // index of the largest bin
  bool found = false;
};

// Largest bin in [first, last] (inclusive) of an amplitude spectrum with uniform bin
// spacing `binWidth` and frequency `f0` at index 0, refined by Grandke's interpolation.
SpectralPeak hannPeak(const double* amplitude, std::size_t bins, double f0, double binWidth,
                      std::size_t first, std::size_t last);

}  // namespace rotorsim
