// Min-max decimation of a growing series for drawing: at most two points (the minimum and the maximum, in
// time order) per bucket of equal time width, so that peaks survive, as the server's ReadTimeHistory
// max_points does (server/decimate.h). Series up to `limit` points are returned as they are.
export function decimate(t, v, buckets, limit) {
  const n = t.length;
  if (n <= limit || n < 3 || buckets < 1) return [t, v];
  const t0 = t[0], t1 = t[n - 1];
  const width = (t1 - t0) / buckets || 1;
  const ot = [], ov = [];
  let i = 0;
  while (i < n) {
    const b = Math.min(buckets - 1, Math.floor((t[i] - t0) / width));
    const end_t = t0 + (b + 1) * width;
    let imin = i, imax = i;
    let j = i;
    for (; j < n && (t[j] < end_t || b === buckets - 1); ++j) {
      const x = v[j];
      if (x === null) continue;
      if (x < v[imin] || v[imin] === null) imin = j;
      if (x > v[imax] || v[imax] === null) imax = j;
    }
    if (j === i) j = i + 1;
    const a = Math.min(imin, imax), c = Math.max(imin, imax);
    ot.push(t[a]); ov.push(v[a]);
    if (c !== a) { ot.push(t[c]); ov.push(v[c]); }
    i = j;
  }
  return [ot, ov];
}
