// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The lines both pipeline benchmarks print about the look of a result: the
// mean angle between adjacent face normals on changed and unchanged faces
// (mesh_roughness()), and what the smoothing of Step 3 did to the changed
// ones, with its share of the pipeline's time (its measuring timed apart).

#ifndef TOPOSIMP_BENCH_ROUGHNESS_LINES_H
#define TOPOSIMP_BENCH_ROUGHNESS_LINES_H

#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>

#include <cstdio>
#include <string>

namespace toposimp_bench {

// `pipeline_seconds`: the time of the run without reading and writing.
inline std::string roughness_lines(const CGAL::Topological_simplification::Shape_simplification_result& r,
                                   double pipeline_seconds)
{
  const auto rough = CGAL::Topological_simplification::mesh_roughness(r.mesh);
  char buf[512];
  std::snprintf(buf, sizeof buf, "\n     roughness: changed %.1f deg (%zu faces), unchanged %.1f deg",
                rough.changed_degrees, rough.changed_faces, rough.unchanged_degrees);
  std::string out = buf;
  const auto& s = r.smoothing;
  if(!s.ran)
    return out + "; not smoothed";
  double t_smoothing = 0;
  for(const auto& p : r.phases)
    if(p.name == "smoothing")
      t_smoothing = p.seconds;
  const double smoothing = t_smoothing - s.seconds_measuring, rest = pipeline_seconds - s.seconds_measuring;
  std::snprintf(buf, sizeof buf,
                "\n     smoothing: changed %.1f -> %.1f deg, %zu of %zu vertices moved, %zu moves undone, %.2f s "
                "(+ %.2f s measuring) = %.1f %% of the pipeline%s",
                s.changed_roughness_before, s.changed_roughness_after, s.moved_vertices, s.region_vertices,
                s.rejected_moves, smoothing, s.seconds_measuring, 100 * smoothing / rest,
                s.reverted ? ", REVERTED" : "");
  return out + buf;
}

} // namespace toposimp_bench

#endif // TOPOSIMP_BENCH_ROUGHNESS_LINES_H
