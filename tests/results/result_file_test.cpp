// result.json: what the writer writes, the reader reads back (the verify command, batch
// resume and warm starts depend on it), and malformed files are bad input naming the file.
#include "modsynth/results/result_file.hpp"

#include <gtest/gtest.h>

#include "modsynth/results/output_folder.hpp"
#include "modsynth/results/trajectory_csv.hpp"
#include "modsynth/results/xml_text.hpp"
#include "modsynth/task/input_error.hpp"

namespace modsynth::results {
namespace {

Result sample() {
  Result r;
  r.task = "t";
  r.status = Status::Partial;
  r.time_s = 1.25;
  DesignResult d;
  d.id = 1;
  d.dof = 2;
  d.modules = {"dh-module", "dh-module"};
  d.parameters = {{"link_1.length", 0.3}, {"link_1.twist", 1.1}, {"link_2.length", 0.25}};
  d.urdf = designUrdfName(1);
  d.joint_names = {"joint_1", "joint_2"};
  d.tip_link = "end_effector";
  TargetResult t;
  t.target = 1;
  t.q = {0.1, -0.2};
  t.position_error = 1e-4;
  t.max_torque_ratio = 0.5;
  d.targets.push_back(t);
  d.trajectory = designTrajectoryName(1);
  d.trajectory_rows = 7;
  d.trajectory_min_clearance = 0.01;
  d.segments.push_back({0, -1, "failed", 5, 0.25, 1234, "torque: it needs more"});
  d.trajectory_reason = "segment 1 (target 0 to a via point) is failed";
  d.motion.max_torque_ratio = 0.75;
  d.motion.max_torque_joint = 2;
  d.picture = designPictureName(1);
  d.nlp = {"acceptable", 1, true};
  r.designs.push_back(d);
  r.unreached_targets = {0};
  r.via_points.push_back(Eigen::Vector3d(0.1, 0.2, 0.3));
  r.refinement.push_back({0, 1, {Eigen::Vector3d(0.1, 0.2, 0.3)}, ""});
  r.time_limited = true;
  r.nlp_solves = 3;
  r.nlp_iterations = 117;
  r.nlp_longest_time_s = 0.25;
  return r;
}

TEST(ResultFile, WhatIsWrittenReadsBackTheSame) {
  const Result r = sample();
  const std::string text = resultJson(r);
  const Result back = parseResultJson(text, "result.json");
  EXPECT_EQ(resultJson(back), text);
  ASSERT_EQ(back.designs.size(), 1u);
  EXPECT_EQ(back.designs[0].segments[0].to, -1);  // "via"
  EXPECT_EQ(back.designs[0].targets[0].q, r.designs[0].targets[0].q);
  EXPECT_TRUE(std::isinf(back.designs[0].targets[0].min_clearance));  // null: no obstacles
  EXPECT_EQ(back.status, Status::Partial);
  EXPECT_TRUE(back.time_limited);
  EXPECT_EQ(back.nlp_solves, 3);
  EXPECT_EQ(back.nlp_iterations, 117);
  EXPECT_EQ(back.nlp_longest_time_s, 0.25);
  // One target reached: no tour, so no ratio (null), and the motion's and trajectory's
  // figures read back.
  EXPECT_NE(text.find("\"path_length_ratio\": null"), std::string::npos);
  EXPECT_NE(text.find("\"trajectory_reason\": \"segment 1 (target 0 to a via point) is failed\""), std::string::npos);
  EXPECT_EQ(back.designs[0].motion.max_torque_joint, 2);
  EXPECT_EQ(back.designs[0].segments[0].reason, "torque: it needs more");
}

TEST(ResultFile, MalformedFilesAreBadInputNamingTheFile) {
  for (const char* text : {"{", "[]", R"({"format": 1})", R"({"format": 2, "task": "t", "status": "solved", "designs": []})",
                           R"({"format": 1, "task": "t", "status": "done", "designs": []})",
                           R"({"format": 1, "task": "t", "status": "solved", "designs": [{"id": "x"}]})"}) {
    try {
      parseResultJson(text, "out/result.json");
      FAIL() << text;
    } catch (const task::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("out/result.json: ", 0), 0u) << e.what();
    }
  }
}

TEST(TrajectoryCsv, RowsReadBackBitForBit) {
  TrajectoryRows rows;
  rows.t = {0.0, 0.5};
  rows.q = {Eigen::Vector2d(0.1, M_PI), Eigen::Vector2d(-1.0 / 3.0, 1e-300)};
  rows.qd = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(2.0 / 3.0, -1e-17)};
  rows.qdd = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-7.0, 1.0 / 7.0)};
  const std::string csv = trajectoryCsv({"joint_1", "joint_2"}, rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,joint_1,joint_2");
  const auto back = parseTrajectoryCsv(csv, "t.csv", 2);
  ASSERT_EQ(back.q.size(), 2u);
  EXPECT_EQ(back.q[0], rows.q[0]);
  EXPECT_EQ(back.q[1], rows.q[1]);
  EXPECT_EQ(back.t, rows.t);
  EXPECT_TRUE(back.qd.empty());
  const std::string motion = motionCsv({"joint_1", "joint_2"}, rows);
  EXPECT_EQ(motion.substr(0, motion.find('\n')), "t,joint_1,joint_2,joint_1_vel,joint_2_vel,joint_1_acc,joint_2_acc");
  const auto full = parseTrajectoryCsv(motion, "m.csv", 2, true);
  ASSERT_EQ(full.qdd.size(), 2u);
  EXPECT_EQ(full.q[1], rows.q[1]);
  EXPECT_EQ(full.qd[1], rows.qd[1]);
  EXPECT_EQ(full.qdd[1], rows.qdd[1]);
  EXPECT_THROW(parseTrajectoryCsv(motion, "m.csv", 2), task::InputError);  // 7 columns, not 3
  EXPECT_THROW(parseTrajectoryCsv(csv, "t.csv", 3), task::InputError);
  EXPECT_THROW(parseTrajectoryCsv("t,joint_1\n0,nan\n", "t.csv", 1), task::InputError);
  EXPECT_THROW(parseTrajectoryCsv("t,joint_1\n0,1x\n", "t.csv", 1), task::InputError);
}

// What another tool may write: CRLF line ends, blanks or a '+' before a number, no final
// newline, blank lines. An empty cell or a trailing comma is an error naming the line.
TEST(TrajectoryCsv, ReadsWhatOtherWritersProduceAndNamesTheBadLine) {
  const auto rows = parseTrajectoryCsv("t,joint_1\r\n0, 1.5\r\n\r\n0.25,+2e-3", "t.csv", 1);
  ASSERT_EQ(rows.q.size(), 2u);
  EXPECT_EQ(rows.t, (std::vector<double>{0.0, 0.25}));
  EXPECT_EQ(rows.q[0][0], 1.5);
  EXPECT_EQ(rows.q[1][0], 2e-3);
  EXPECT_TRUE(parseTrajectoryCsv("t,joint_1\n", "t.csv", 1).q.empty());
  EXPECT_THROW(parseTrajectoryCsv("", "t.csv", 1), task::InputError);
  for (const char* bad : {"t,joint_1\n0,\n", "t,joint_1\n0,1,\n", "t,joint_1\n,1\n", "t,joint_1\n0,1 \n"}) {
    try {
      parseTrajectoryCsv(bad, "t.csv", 1);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const task::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("t.csv:2:"), std::string::npos) << e.what();
    }
  }
}

TEST(XmlText, MarkupInATaskNameStaysText) {
  EXPECT_EQ(xmlEscape("</text><script>alert(1)</script>"), "&lt;/text&gt;&lt;script&gt;alert(1)&lt;/script&gt;");
  EXPECT_EQ(xmlEscape("a\"<b>&c'"), "a&quot;&lt;b&gt;&amp;c&apos;");
  EXPECT_EQ(xmlEscape(std::string("bell\x07")), "bell");
}

}  // namespace
}  // namespace modsynth::results
