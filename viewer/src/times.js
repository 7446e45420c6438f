// Lookups on the sorted time columns of a run's files (samples, frames, replanning steps).

// How many of the ascending `times` are at or before t (a tolerance of 1e-9 s for times written as text).
export function countAtOrBefore(times, t) {
  let lo = 0, hi = times.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t + 1e-9) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
