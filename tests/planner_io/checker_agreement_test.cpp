// `namo check` (core/planner/plan_check) and the independent checker
// shared/tools/namo_check.py must give the same verdict: the same exit code
// and the same rule, on the hand-written plans of tests/planner_io/plans
// (valid ones and one per broken rule) and on any planner goldens
// (tests/planner/golden/*.plan.json). Skipped when ../shared is absent.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "port/host/plan_io.hpp"

namespace namo::port::host {
namespace {

constexpr const char* kReference = "../shared/tools/namo_check.py";

struct Reference {
  int exitCode = -1;
  std::string rule;
  std::string output;
};

// Runs namo_check.py once for all pairs (importing shapely takes about a
// second): a small driver calls its main() per pair and prints the exit code
// before each answer.
std::vector<Reference> runReference(const std::vector<std::pair<std::string, std::string>>& pairs) {
  const std::string list = (std::filesystem::temp_directory_path() / "namo_agreement_pairs.txt").string();
  {
    std::ofstream out(list);
    for (const auto& [scene, plan] : pairs) out << scene << "\t" << plan << "\n";
  }
  const std::string driver =
      "import io, sys, contextlib\n"
      "sys.path.insert(0, '../shared/tools')\n"
      "import namo_check\n"
      "for line in open(sys.argv[1]):\n"
      "    scene, plan = line.rstrip('\\n').split('\\t')\n"
      "    buf = io.StringIO()\n"
      "    with contextlib.redirect_stdout(buf):\n"
      "        rc = namo_check.main([scene, plan])\n"
      "    print('@@ %d %s' % (rc, buf.getvalue().strip().replace('\\n', ' ')))\n";
  const std::string script = (std::filesystem::temp_directory_path() / "namo_agreement_driver.py").string();
  {
    std::ofstream out(script);
    out << driver;
  }
  std::vector<Reference> refs;
  FILE* pipe = popen(("/usr/bin/python3 " + script + " " + list + " 2>&1").c_str(), "r");
  if (!pipe) return refs;
  std::string all;
  std::array<char, 1024> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) all += buf.data();
  pclose(pipe);
  std::istringstream lines(all);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("@@ ", 0) != 0) continue;
    Reference r;
    r.exitCode = std::atoi(line.c_str() + 3);
    r.output = line.substr(line.find(' ', 3) + 1);
    if (r.exitCode == 0) {
      r.rule = "ok";
    } else if (r.exitCode == 2) {
      r.rule = "unreadable";
    } else if (r.output.rfind("invalid: format", 0) == 0) {
      r.rule = "format";
    } else if (r.output.rfind("invalid: rule ", 0) == 0) {
      r.rule = r.output.substr(14, 1);
    }
    refs.push_back(r);
  }
  return refs;
}

struct Case {
  std::string plan;
  std::string scene;
  int exitCode = 0;
  std::string rule;
};

std::vector<Case> manifest() {
  std::vector<Case> cases;
  std::ifstream in("tests/planner_io/plans/manifest.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Case c;
    ls >> c.plan >> c.scene >> c.exitCode >> c.rule;
    c.plan = "tests/planner_io/plans/" + c.plan;
    cases.push_back(c);
  }
  return cases;
}

TEST(CheckerAgreement, HandWrittenPlansGiveTheExpectedVerdict) {
  const auto cases = manifest();
  ASSERT_GE(cases.size(), 25u);
  int perRule[8] = {};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.plan);
    const PlanFileCheck mine = checkPlanFiles(c.scene, c.plan);
    EXPECT_EQ(mine.exitCode, c.exitCode) << mine.message;
    EXPECT_EQ(mine.rule, c.rule) << mine.message;
    if (c.rule.size() == 1 && c.rule[0] >= '1' && c.rule[0] <= '6') ++perRule[c.rule[0] - '0'];
  }
  for (int rule = 1; rule <= 6; ++rule) EXPECT_GE(perRule[rule], 1) << "no plan breaks rule " << rule;
}

TEST(CheckerAgreement, AgreesWithNamoCheckPy) {
  if (!std::filesystem::exists(kReference)) GTEST_SKIP() << kReference << " not found";
  std::vector<Case> cases = manifest();
  // Planner goldens, paired with the suite scene of the same name.
  if (std::filesystem::exists("tests/planner/golden")) {
    for (const auto& e : std::filesystem::directory_iterator("tests/planner/golden")) {
      const std::string p = e.path().string();
      if (p.size() < 10 || p.substr(p.size() - 10) != ".plan.json") continue;
      std::string name = e.path().filename().string();
      name = name.substr(0, name.size() - 10);
      const std::string scene = "data/scenes/" + name + ".scene.json";
      if (std::filesystem::exists(scene)) cases.push_back({p, scene, -1, ""});
    }
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const Case& c : cases) pairs.emplace_back(c.scene, c.plan);
  const std::vector<Reference> refs = runReference(pairs);
  ASSERT_EQ(refs.size(), cases.size()) << "namo_check.py did not answer for every plan";
  int agree = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Reference& ref = refs[i];
    SCOPED_TRACE(c.plan);
    const PlanFileCheck mine = checkPlanFiles(c.scene, c.plan);
    // namo's exit-code contract makes a document that is not a plan bad
    // input (2); namo_check.py calls it an invalid plan (1). Same verdict.
    const int expected = mine.exitCode == 2 && mine.rule == "format" && ref.exitCode == 1 ? 2 : ref.exitCode;
    EXPECT_EQ(mine.exitCode, expected) << "namo: " << mine.message << "\npy:   " << ref.output;
    EXPECT_EQ(mine.rule, ref.rule) << "namo: " << mine.message << "\npy:   " << ref.output;
    if (mine.exitCode == expected && mine.rule == ref.rule) ++agree;
  }
  std::printf("checker agreement: %d of %zu plans\n", agree, cases.size());
}

}  // namespace
}  // namespace namo::port::host
