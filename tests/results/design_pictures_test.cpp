// The pictures of a design: the SVG names every target in its legend, draws a mesh
// obstacle's every triangle, marks the base and every joint and carries a scale bar; the
// HTML view's data is the URDF it was given, the rows it was given (the targets' rows
// among them), and nothing in the task can end its script elements early.
#include <random>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "modsynth/results/design_svg.hpp"
#include "modsynth/results/design_view.hpp"
#include "modsynth/task/task_reader.hpp"
#include "modsynth/urdf/urdf_writer.hpp"
#include "test_support.hpp"

namespace modsynth::results {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

task::TaskSpec meshTask(const std::string& name) {
  return task::readTaskText("format: 1\nname: '" + name + "'\ncatalog: dh\nrobot: {dof: {min: 3, max: 3}}\n"
                            "targets:\n  - position: [0.3, 0.1, 0.2]\n  - position: [0.1, 0.3, 0.2]\n"
                            "  - position: [-0.2, 0.2, 0.3]\nobstacles:\n"
                            "  - {type: mesh, file: meshes/cube.stl}\n"
                            "  - {type: sphere, center: [-0.4, 0, 0.2], radius: 0.1}\n",
                            std::string(MODSYNTH_SOURCE_DIR) + "/data/tasks/picture.yaml");
}

TEST(DesignSvg, LegendMarksScaleAndMeshTriangles) {
  const task::TaskSpec task = meshTask("pictures");
  const scene::Scene scene(task);
  std::mt19937 rng(3);
  const auto arm = testing::randomDhArm(rng, 3);
  const std::vector<Eigen::VectorXd> poses = {arm.q, arm.q * 0.5};
  const std::string svg = designSvg(task, scene, arm.chain, arm.d, {0, 2}, poses, poses);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(count(svg, ">target " + std::to_string(i) + "<"), 1) << i;
  EXPECT_EQ(count(svg, ">base<"), 1);
  // The base in each of the 3 views and the legend; 3 joints x 2 poses x 3 views + legend.
  EXPECT_EQ(count(svg, "width=\"8\" height=\"8\" fill=\"black\""), 3 + 1);
  EXPECT_EQ(count(svg, "r=\"2.5\" fill=\"white\""), 3 * 2 * 3 + 1);
  EXPECT_EQ(count(svg, " m</text>"), 3);  // a scale bar per view
  const std::size_t triangles = scene.shapes()[0].mesh->mesh().triangles.size();
  ASSERT_GT(triangles, 0u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("<path d=\"([^\"]*)\" fill=\"#999\"")));
  EXPECT_EQ(count(m[1].str(), "Z"), static_cast<int>(triangles));  // one view's mesh path
  // The poses are drawn in their targets' colours (pose 2 is target 2's).
  EXPECT_NE(svg.find(std::string("stroke=\"") + targetColour(2) + "\" stroke-width=\"3\""), std::string::npos);
}

TEST(DesignHtml, CarriesTheUrdfAndTheRowsAndCannotBeBrokenOutOf) {
  if (!designViewAvailable()) GTEST_SKIP() << "built without three.js";
  const task::TaskSpec task = meshTask("</script><script>alert(1)</script>");
  const scene::Scene scene(task);
  std::mt19937 rng(4);
  const auto arm = testing::randomDhArm(rng, 3);
  const urdf::UrdfModel robot = urdf::readUrdf(urdf::urdfText(arm.chain, arm.d, {}));
  TrajectoryRows rows;
  for (int i = 0; i < 7000; ++i) {  // more than the view keeps: drawn at a stride
    rows.t.push_back(0.01 * i);
    rows.q.push_back(arm.q * (i / 7000.0));
  }
  ViewInput in;
  in.title = task.name;
  in.robot = &robot;
  in.tool_link = urdf::kToolLink;
  in.rows = &rows;
  in.target_rows = {0, 3333, 6999};
  in.targets = {0, 1, 2};
  const std::string html = designHtml(task, scene, in);
  EXPECT_EQ(count(html, "</script>"), 3) << "the title must not close a script";
  // (std::regex recurses per character: too deep for a page of this size.)
  const std::string open = "<script type=\"application/json\" id=\"design-data\">";
  const std::size_t begin = html.find(open);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  const auto data = nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
  EXPECT_EQ(data["robot"]["links"].size(), robot.links.size());
  EXPECT_EQ(data["robot"]["joints"].size(), robot.joints.size());
  std::size_t visuals = 0;
  for (const auto& l : robot.links) visuals += l.visuals.size();
  std::size_t drawn = 0;
  for (const auto& l : data["robot"]["links"]) drawn += l["visuals"].size();
  EXPECT_EQ(drawn, visuals);
  EXPECT_LE(data["rows"]["t"].size(), 5000u);
  for (std::size_t k = 0; k < in.target_rows.size(); ++k) {
    const int r = data["target_rows"][k];
    EXPECT_EQ(data["rows"]["t"][r].get<double>(), rows.t[in.target_rows[k]]) << k;
    for (int j = 0; j < 3; ++j) EXPECT_EQ(data["rows"]["q"][r][j].get<double>(), rows.q[in.target_rows[k]][j]);
  }
  EXPECT_EQ(data["obstacles"][0]["triangles"].size(), 3 * scene.shapes()[0].mesh->mesh().triangles.size());
  EXPECT_EQ(data["targets"].size(), 3u);
}

}  // namespace
}  // namespace modsynth::results
