#include "scx/experiments/viewer_outputs.h"

#include <zlib.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/maps/mesh.h"
#include "scx/sim/world_loader.h"
#include "viewer_bytes.h"

namespace scx::experiments {
namespace {

// zlib's default level: on the 15-min default mission's SC timeline (140 MB raw) 12.8 MB in 4.7 s,
// where level 9 takes 38 s for 12.5 MB and level 1 1.9 s for 15.4 MB.
constexpr int kGzipLevel = 6;

void putMesh(ViewerBytes& out, const std::vector<Eigen::Vector3f>& vertices,
             const std::vector<Eigen::Vector3i>& triangles, const std::vector<float>& attribute) {
  out.append("SCXVMSH1", 8);
  out.put(static_cast<uint32_t>(vertices.size()));
  for (const auto& v : vertices) out.append(v.data(), 12);
  out.put(static_cast<uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    const Eigen::Matrix<uint32_t, 3, 1> u = t.cast<uint32_t>();
    out.append(u.data(), 12);
  }
  out.putAll(attribute);
}

void writeScTimeline(const ViewerRecord& r, double voxel_size, const std::string& path) {
  ViewerBytes out;
  out.append("SCXVSC01", 8);
  out.put(voxel_size);
  out.put(static_cast<uint32_t>(kScConfidenceLevels));
  out.put(static_cast<uint32_t>(r.sample_times.size()));
  out.putAll(r.sample_times);
  out.putAll(r.events_per_sample);
  // Differences to the previous entry (which gzip compresses to a fraction of the values).
  out.put(static_cast<uint32_t>(r.sc_voxels.size()));
  core::VoxelIndex previous = core::VoxelIndex::Zero();
  for (const auto& v : r.sc_voxels) {
    const core::VoxelIndex d = v - previous;
    out.append(d.data(), 12);
    previous = v;
  }
  for (const auto& v : r.sc_voxels) out.put(r.firstObservedSample(v));
  out.put(static_cast<uint32_t>(r.events.size()));
  size_t e = 0;
  for (const uint32_t count : r.events_per_sample)
    for (uint32_t k = 0, last = 0; k < count; ++k, ++e) {
      out.put(r.events[e].voxel - last);  // modulo 2^32
      last = r.events[e].voxel;
    }
  for (const auto& e : r.events) out.put(e.state);
  for (const auto& e : r.events) out.put(e.label);
  writeGzipFile(path, out.raw);
}

void writeWorldMesh(const sim::World& world, const std::string& path) {
  const sim::TriangleSoup soup = world.triangulate();
  ViewerBytes out;
  putMesh(out, soup.vertices, soup.triangles, std::vector<float>(soup.labels.begin(), soup.labels.end()));
  writeGzipFile(path, out.raw);
}

// Each triangle appears when the voxel holding its centroid was first measured.
void writeMeasuredMesh(const maps::Mesh& mesh, double voxel_size, const ViewerRecord& r, const std::string& path) {
  std::vector<float> times;
  times.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f centroid = (mesh.vertices[t.x()] + mesh.vertices[t.y()] + mesh.vertices[t.z()]) / 3.0f;
    const uint32_t s = r.firstObservedSample(core::voxelIndex(centroid.cast<double>(), voxel_size));
    times.push_back(s == ViewerRecord::kNever ? static_cast<float>(r.sample_times.back())
                                              : static_cast<float>(r.sample_times[s]));
  }
  ViewerBytes out;
  putMesh(out, mesh.vertices, mesh.triangles, times);
  writeGzipFile(path, out.raw);
}

void writePlannerSteps(const std::vector<PlannerStepRecord>& steps, const std::string& path) {
  ViewerBytes out;
  out.append("SCXVPLN1", 8);
  out.put(static_cast<uint32_t>(steps.size()));
  auto putPoint = [&out](const Eigen::Vector3d& p) {
    const Eigen::Vector3f f = p.cast<float>();
    out.append(f.data(), 12);
  };
  for (const PlannerStepRecord& step : steps) {
    const planners::PlanningData& d = step.data;
    out.put(step.time);
    out.put(static_cast<int32_t>(d.chosen));
    out.put(static_cast<uint32_t>(d.candidates.size()));
    for (const auto& c : d.candidates)
      for (const int v : {c.id, c.parent, c.cluster}) out.put(static_cast<int32_t>(v));
    for (const auto& c : d.candidates) {
      putPoint(c.position);
      for (const double v : {c.yaw, c.gain, c.cost, c.utility}) out.put(static_cast<float>(v));
    }
    out.put(static_cast<uint32_t>(d.clusters.size()));
    for (const auto& c : d.clusters) {
      out.put(static_cast<int32_t>(c.id));
      putPoint(c.centroid);
      out.put(static_cast<uint32_t>(c.voxels.size()));
      for (const auto& v : c.voxels) putPoint(v);
    }
    out.put(static_cast<uint32_t>(d.tour.size()));
    for (const int id : d.tour) out.put(static_cast<int32_t>(id));
  }
  writeGzipFile(path, out.raw);
}

}  // namespace

void writeGzipFile(const std::string& path, const std::vector<uint8_t>& raw) {
  z_stream z{};
  if (deflateInit2(&z, kGzipLevel, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error(path + ": cannot start gzip compression");
  std::vector<uint8_t> out(deflateBound(&z, raw.size()) + 64);
  z.next_in = const_cast<Bytef*>(raw.data());
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw Error(path + ": gzip compression failed");
  core::writeFileAtomic(path, out.data(), out.size());
}

void writeViewerOutputs(const Mission& mission, const MissionResult& result, const std::string& dir) {
  const ViewerRecord& record = mission.viewerRecord();
  if (record.sample_times.empty()) throw Error(dir + ": the mission sampled nothing for the viewer");
  writeScTimeline(record, mission.scLayer().voxelSize(), dir + "/viewer_sc.bin.gz");
  writeWorldMesh(sim::loadWorld(mission.scenario().world), dir + "/viewer_world.bin.gz");
  maps::Mesh mesh;
  if (mission.measured().surfaceMesh(mesh))  // layers without a surface (OctoMap) write none
    writeMeasuredMesh(mesh, mission.measured().voxelSize(), record, dir + "/viewer_mesh.bin.gz");
  const MissionOptions& o = mission.scenario().mission;
  if (o.record_planner && o.replay.empty())  // a replayed mission flies no planner
    writePlannerSteps(result.planner_steps, dir + "/viewer_planner.bin.gz");
}

}  // namespace scx::experiments
