#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "modsynth/kinematics/forward_kinematics.hpp"
#include "modsynth/math/rotation.hpp"
#include "modsynth/results/design_svg.hpp"
#include "modsynth/results/xml_text.hpp"

namespace modsynth::results {
namespace {

constexpr double kPanel = 360.0, kPad = 24.0;
const std::array<const char*, 8> kColors = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd",
                                            "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

constexpr std::size_t kMaxSvgTriangles = 5000;  // larger meshes are drawn as their box

struct View {
  int u, v;  // world axes shown as horizontal and vertical
  const char* title;
};
const std::array<View, 3> kViews = {{{0, 1, "top (x right, y up)"}, {0, 2, "front (x right, z up)"},
                                     {1, 2, "side (y right, z up)"}}};

}  // namespace

const char* targetColour(int i) { return kColors[static_cast<std::size_t>(i) % kColors.size()]; }

// A round length near a quarter of `span`, for the scale bar: 1, 2 or 5 times a power of ten.
double scaleBarLength(double span) {
  const double raw = span / 4.0, decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade <= raw) return m * decade;
  return decade;
}

std::string designSvg(const task::TaskSpec& task, const scene::Scene& scene, const model::Chain& chain,
                      const Eigen::VectorXd& d, const std::vector<int>& pose_targets,
                      const std::vector<Eigen::VectorXd>& pose_q, const std::vector<Eigen::VectorXd>& path_q) {
  kinematics::ChainWorkspace ws(chain);
  // The robot's centre line and its joints at each pose, and the tool along the path.
  std::vector<std::vector<Eigen::Vector3d>> poses, joints;
  std::vector<Eigen::Vector3d> path;
  for (const auto& q : path_q) {
    kinematics::forwardKinematics(chain, ws, q, d);
    path.push_back(ws.p[chain.toolFrame()]);
  }
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  for (const auto& q : pose_q) {
    kinematics::forwardKinematics(chain, ws, q, d);
    base = ws.p[chain.segments.empty() ? 0 : chain.segments.front().from];
    std::vector<Eigen::Vector3d> line{base}, js;
    for (const auto& s : chain.segments) line.push_back(ws.p[s.to]);
    for (const int f : chain.joint_motions) js.push_back(ws.p[f]);
    poses.push_back(line);
    joints.push_back(js);
  }
  // Bounds of everything drawn (obstacles clipped to a sane extent around the robot).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  auto grow = [&](const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  grow(base);
  for (const auto& l : poses)
    for (const auto& p : l) grow(p);
  for (const auto& t : task.targets) grow(t.position);
  for (const auto& o : task.obstacles)
    if (o.type == task::ObstacleType::Sphere) grow(o.center - Eigen::Vector3d::Constant(o.radius)), grow(o.center + Eigen::Vector3d::Constant(o.radius));
  const double span = std::max((hi - lo).maxCoeff(), 0.1) * 1.15;
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  const double bar = scaleBarLength(span);

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      3 * kPanel, kPanel + 52);
  svg += fmt::format("<text x=\"8\" y=\"{}\">{}: {} joints, {}</text>\n", kPanel + 20, xmlEscape(task.name),
                     chain.numJoints(), xmlEscape(fmt::format("{}", fmt::join(chain.modules, " "))));
  for (int vi = 0; vi < 3; ++vi) {
    const View& v = kViews[vi];
    const double ox = vi * kPanel;
    const double scale = (kPanel - 2 * kPad) / span;
    auto X = [&](const Eigen::Vector3d& p) { return ox + kPanel / 2 + (p[v.u] - mid[v.u]) * scale; };
    auto Y = [&](const Eigen::Vector3d& p) { return kPanel / 2 - (p[v.v] - mid[v.v]) * scale; };
    // Each view is clipped to its panel: a large box (a ceiling) must not spill over.
    svg += fmt::format("<clipPath id=\"view{0}\"><rect x=\"{1}\" y=\"0\" width=\"{2}\" height=\"{3}\"/></clipPath>\n"
                       "<rect x=\"{1}\" y=\"0\" width=\"{2}\" height=\"{3}\" fill=\"none\" stroke=\"#ccc\"/>"
                       "<text x=\"{4}\" y=\"14\">{5}</text>\n<g clip-path=\"url(#view{0})\">\n",
                       vi, ox + 1, kPanel - 2, kPanel, ox + 8, v.title);
    for (std::size_t oi = 0; oi < task.obstacles.size(); ++oi) {
      const task::Obstacle& o = task.obstacles[oi];
      if (o.type == task::ObstacleType::Sphere) {
        svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#bbb\" fill-opacity=\"0.5\"/>\n",
                           X(o.center), Y(o.center), o.radius * scale);
      } else if (o.type == task::ObstacleType::Box) {
        const Eigen::Matrix3d R = math::rotationFromRpyDeg(o.rpy_deg);
        std::string pts;
        for (int c = 0; c < 8; ++c) {  // corners; their projected hull drawn as a polygon of edges
          const Eigen::Vector3d s((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5);
          const Eigen::Vector3d p = o.center + R * s.cwiseProduct(o.size);
          for (int e = 0; e < 3; ++e) {
            if (c & (1 << e)) continue;
            const Eigen::Vector3d s2 = s + Eigen::Vector3d::Unit(e);
            const Eigen::Vector3d p2 = o.center + R * s2.cwiseProduct(o.size);
            pts += fmt::format("M{:.1f},{:.1f}L{:.1f},{:.1f}", X(p), Y(p), X(p2), Y(p2));
          }
        }
        svg += fmt::format("<path d=\"{}\" stroke=\"#888\" fill=\"none\"/>\n", pts);
      } else if (o.type == task::ObstacleType::Ground && v.v == 2) {
        const double y = Y(Eigen::Vector3d(0, 0, o.z));
        svg += fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"#964\" stroke-width=\"2\"/>\n",
                           ox, y, ox + kPanel, y);
      } else if (o.type == task::ObstacleType::Halfspace) {
        // Its surface is a line in a view that looks along it: the normal has no depth.
        const int w = 3 - v.u - v.v;
        const double nu = o.normal[v.u], nv = o.normal[v.v];
        if (std::abs(o.normal[w]) < 1e-9) {
          Eigen::Vector3d p = mid, q = mid;
          const double h = task::planeOffset(o) - o.normal[w] * mid[w];
          p[v.u] = nu * h - nv * 2.0 * span, p[v.v] = nv * h + nu * 2.0 * span;
          q[v.u] = nu * h + nv * 2.0 * span, q[v.v] = nv * h - nu * 2.0 * span;
          svg += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#964\" "
                             "stroke-width=\"2\"/>\n",
                             X(p), Y(p), X(q), Y(q));
        }
      } else if ((o.type == task::ObstacleType::Mesh || o.type == task::ObstacleType::Cylinder) && oi < scene.shapes().size() &&
                 scene.shapes()[oi].mesh) {
        // Its triangles, filled faintly (their overlaps read as the mesh's thickness);
        // a very large mesh as its bounding box.
        const geometry::TriangleMesh& mesh = scene.shapes()[oi].mesh->mesh();
        std::string tris;
        if (mesh.triangles.size() <= kMaxSvgTriangles) {
          for (const auto& f : mesh.triangles)
            tris += fmt::format("M{:.1f},{:.1f}L{:.1f},{:.1f}L{:.1f},{:.1f}Z", X(mesh.vertices[f[0]]), Y(mesh.vertices[f[0]]),
                                X(mesh.vertices[f[1]]), Y(mesh.vertices[f[1]]), X(mesh.vertices[f[2]]), Y(mesh.vertices[f[2]]));
        } else {
          tris = fmt::format("M{0:.1f},{1:.1f}L{2:.1f},{1:.1f}L{2:.1f},{3:.1f}L{0:.1f},{3:.1f}Z", X(mesh.lo), Y(mesh.lo),
                             X(mesh.hi), Y(mesh.hi));
        }
        svg += fmt::format("<path d=\"{}\" fill=\"#999\" fill-opacity=\"0.08\" stroke=\"#999\" stroke-width=\"0.3\"/>\n", tris);
      }
    }
    std::string p;
    for (const auto& x : path) p += fmt::format("{}{:.1f},{:.1f}", p.empty() ? "M" : "L", X(x), Y(x));
    svg += fmt::format("<path d=\"{}\" stroke=\"black\" stroke-dasharray=\"3,3\" fill=\"none\"/>\n", p);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const char* colour = targetColour(i < pose_targets.size() ? pose_targets[i] : static_cast<int>(i));
      std::string l;
      for (const auto& x : poses[i]) l += fmt::format("{}{:.1f},{:.1f}", l.empty() ? "M" : "L", X(x), Y(x));
      svg += fmt::format("<path d=\"{}\" stroke=\"{}\" stroke-width=\"3\" fill=\"none\" stroke-linejoin=\"round\"/>\n",
                         l, colour);
      for (const auto& j : joints[i])
        svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" fill=\"white\" stroke=\"black\"/>\n", X(j), Y(j));
    }
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"8\" height=\"8\" fill=\"black\"/>\n", X(base) - 4, Y(base) - 4);
    for (std::size_t i = 0; i < task.targets.size(); ++i)
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"black\"/>\n",
                         X(task.targets[i].position), Y(task.targets[i].position), targetColour(static_cast<int>(i)));
    svg += "</g>\n";
    // The axes of this view and a scale bar, bottom left.
    const char* names = "xyz";
    const double ax = ox + 14, ay = kPanel - 14;
    svg += fmt::format("<path d=\"M{0},{1}h24M{0},{1}v-24\" stroke=\"black\"/><text x=\"{2}\" y=\"{3}\">{4}</text>"
                       "<text x=\"{5}\" y=\"{6}\">{7}</text>\n",
                       ax, ay, ax + 27, ay + 4, names[v.u], ax - 3, ay - 27, names[v.v]);
    svg += fmt::format("<path d=\"M{0:.1f},{1}h{2:.1f}M{0:.1f},{3}v6M{4:.1f},{3}v6\" stroke=\"black\" stroke-width=\"1.5\"/>"
                       "<text x=\"{5:.1f}\" y=\"{6}\" text-anchor=\"middle\">{7:g} m</text>\n",
                       ax + 50, ay, bar * scale, ay - 3, ax + 50 + bar * scale, ax + 50 + bar * scale / 2, ay - 6, bar);
  }
  // The legend: which colour is which target, and the marks.
  double lx = 8;
  const double ly = kPanel + 40;
  for (std::size_t i = 0; i < task.targets.size(); ++i) {
    svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{}\" r=\"4\" fill=\"{}\" stroke=\"black\"/><text x=\"{:.1f}\" y=\"{}\">target {}</text>\n",
                       lx + 4, ly - 4, targetColour(static_cast<int>(i)), lx + 11, ly, i);
    lx += 66;
  }
  svg += fmt::format("<rect x=\"{0:.1f}\" y=\"{1}\" width=\"8\" height=\"8\" fill=\"black\"/><text x=\"{2:.1f}\" y=\"{3}\">base</text>"
                     "<circle cx=\"{4:.1f}\" cy=\"{5}\" r=\"2.5\" fill=\"white\" stroke=\"black\"/><text x=\"{6:.1f}\" y=\"{3}\">joint</text>"
                     "<path d=\"M{7:.1f},{5}h20\" stroke=\"black\" stroke-dasharray=\"3,3\"/><text x=\"{8:.1f}\" y=\"{3}\">tool path; "
                     "the arm at each target in its colour; grey: obstacles</text>\n",
                     lx + 6, ly - 8, lx + 18, ly, lx + 54, ly - 4, lx + 62, lx + 94, lx + 118);
  svg += "</svg>\n";
  return svg;
}

}  // namespace modsynth::results
