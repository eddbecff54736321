// Analysis of the caisson force series (DESIGN.md §4, "Analysis the users do on every run",
// item 5): the reference study's smoothing filter, the segmentation of the series into waves, and per
// wave the first maximum F1 (the short, high impact of the water on the wall) and the second maximum F2
// (the water column falling back after its run-up). Pure functions: no I/O.
//
// Filter. A moving average over N = 10 samples applied P = 5 times (the reference's filter). N is even,
// so one pass cannot be centred: passes 1, 3, 5 average samples i−5 … i+4 and passes 2, 4 samples
// i−4 … i+5. The composite kernel is a 46-sample discrete B-spline (0.46 s wide at a series interval of
// 0.01 s; standard deviation √(P(N²−1)/12) = 6.4 samples) whose centre lies half a sample before i: the
// filtered series lags the raw one by Δt/2. The window is in samples, not seconds, as in the reference,
// so its width in time follows output.series_interval. Edges: before every pass the series is extended by
// point reflection about its end samples (x₋ₖ = 2x₀ − xₖ, x_{n−1+k} = 2x_{n−1} − x_{n−1−k}), so that a
// constant and a linear trend stay exact (a linear one shifted by the Δt/2 lag) up to the ends; the first
// and last 23 samples are smoothed by a partly reflected window.
//
// Waves. The period T is the wave's (the case's wavemaker period). The fundamental F ≈ c + A cos(ωt − φ),
// ω = 2π/T, is fitted by least squares over the settled part of the series (wave_analysis.hpp
// fit_harmonic); its troughs t_n = (φ + π)/ω + nT are the nominal wave boundaries, each moved to the
// lowest sample of the filtered force within ±T/4 of it. Both maxima of a wave lie near the crest of the
// fundamental, half a period from these boundaries, so a deep dip between F1 and F2 never splits a wave
// (a zero up-crossing of F − mean would). Only whole waves (both boundaries with their ±T/4 search
// window inside the series) are returned.
//
// F1 and F2 in one wave (the rule; PeakRule holds its two parameters):
//   1. local maxima of the filtered force strictly inside the wave (a plateau counts once, at its middle);
//   2. significant: topographic prominence within the wave ≥ min_prominence × range, range = max − min
//      of the wave (prominence as scipy.signal.peak_prominences defines it: the height above the higher of
//      the two lowest points reached before a higher sample or the wave's boundary, on either side), and
//      height ≥ min + min_height × range (a noise bump in the trough between waves is neither F1 nor F2);
//   3. F1 = the highest significant maximum within min_separation × T of the first one (two close impact
//      spikes are one F1; the time of the higher one is t_F1);
//   4. F2 = the highest significant maximum at least min_separation × T after t_F1 with a dip before it:
//      the lowest force between F1 and it lies ≥ min_prominence × range below the lower of the two.
//      F2 may be higher than F1 ("lower or comparable"). Without one (a single-hump, quasi-standing wave)
//      F2 is absent: the wave counts for F1 and not for F2, and the F2 statistics give their own count.
//      Equal maxima: the earlier is taken.
//   A wave without any significant maximum (a flat series) has neither.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace wavesph {

// The reference's filter: a moving average over `window` samples applied `passes` times (see above).
std::vector<double> moving_average(std::span<const double> x, int window = 10, int passes = 5);

struct PeakRule {
  double min_prominence = 0.1;  // fraction of the wave's range (max − min of the filtered force) [-]
  double min_height = 0.3;      // fraction of the range above the wave's minimum [-]
  double min_separation = 0.1;  // F2 at least this fraction of T after F1; maxima closer to the first
                                // significant one belong to F1 [-]
};

// One wave of the force series: samples [begin, end] (both boundaries included, they are troughs).
struct WaveWindow {
  std::size_t begin = 0, end = 0;
  double t_start = 0, t_end = 0;  // [s]
};

// The waves of the series f(t) of period T [s], the fundamental fitted over t ≥ t_fit_from (over the whole
// series when less than one period lies after t_fit_from).
std::vector<WaveWindow> force_wave_windows(std::span<const double> t, std::span<const double> f, double period,
                                           double t_fit_from);

struct Peak {
  std::size_t index = 0;  // sample
  double t = 0;           // [s]
  double value = 0;       // [N/m]
};

struct WavePeaks {
  std::optional<Peak> f1, f2;
};

// F1 and F2 of one wave of the (filtered) force f (the rule above).
WavePeaks wave_peaks(std::span<const double> t, std::span<const double> f, const WaveWindow& w, double period,
                     const PeakRule& rule = {});

// Statistics of one maximum over the waves that have it. std is the sample standard deviation (n − 1);
// NaN for fewer than two values, and mean, max, min NaN for none.
struct PeakStats {
  std::size_t count = 0;
  double mean = 0, std = 0, max = 0, min = 0;
};
PeakStats peak_stats(std::span<const double> values);

}  // namespace wavesph
