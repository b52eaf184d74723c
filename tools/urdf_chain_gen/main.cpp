// urdf_chain_gen: writes the constexpr kinematic chains and the whole-robot
// model of core/control from a URDF (read by port/host/urdf_chain, the same
// code the `namo fk`/`namo ik` commands use).
//
//   urdf_chain_gen --urdf data/robots/jvrc1/jvrc1.urdf
//                  --chains tools/urdf_chain_gen/jvrc1_chains.txt
//                  --out core/control/generated/jvrc1_chains.hpp [--check]
//   urdf_chain_gen --urdf data/robots/jvrc1/jvrc1.urdf --model kJvrc1
//                  --sole-left L_ANKLE_P_S=data/robots/jvrc1/meshes/L_ANKLE_P_S.obj
//                  --sole-right R_ANKLE_P_S=data/robots/jvrc1/meshes/R_ANKLE_P_S.obj
//                  --model-out core/control/generated/jvrc1_model.hpp [--check]
//
// Both outputs may be asked for at once. --check writes nothing; it exits 1
// when an output differs from what would be written (the staleness tests),
// 0 when identical. Bad arguments exit 2. Paths are written into the
// headers as given, so run it from the repository root with relative paths.
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "port/host/urdf_chain.hpp"

namespace {

namespace host = namo::port::host;

int usage() {
  std::fprintf(stderr,
               "usage: urdf_chain_gen --urdf FILE [--chains LIST --out HEADER]\n"
               "                      [--model NAME --sole-left LINK=OBJ --sole-right LINK=OBJ --model-out HEADER]\n"
               "                      [--check]\n");
  return 2;
}

std::string readFile(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  *ok = static_cast<bool>(in);
  std::ostringstream s;
  if (*ok) s << in.rdbuf();
  return s.str();
}

struct Options {
  std::string urdf, chains, out, model, soleLeft, soleRight, modelOut;
  bool check = false;
};

bool parseArgs(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::string* target = a == "--urdf"         ? &o.urdf
                          : a == "--chains"     ? &o.chains
                          : a == "--out"        ? &o.out
                          : a == "--model"      ? &o.model
                          : a == "--sole-left"  ? &o.soleLeft
                          : a == "--sole-right" ? &o.soleRight
                          : a == "--model-out"  ? &o.modelOut
                                                : nullptr;
    if (a == "--check") {
      o.check = true;
    } else if (target != nullptr && i + 1 < argc) {
      *target = argv[++i];
    } else {
      return false;
    }
  }
  const bool chains = !o.chains.empty() || !o.out.empty();
  const bool model = !o.model.empty() || !o.modelOut.empty() || !o.soleLeft.empty() || !o.soleRight.empty();
  if (o.urdf.empty() || (!chains && !model)) return false;
  if (chains && (o.chains.empty() || o.out.empty())) return false;
  return !model || (!o.model.empty() && !o.modelOut.empty() && !o.soleLeft.empty() && !o.soleRight.empty());
}

std::vector<host::UrdfChain> readChainList(const host::UrdfModel& model, const std::string& list) {
  bool ok = false;
  std::istringstream lines(readFile(list, &ok));
  if (!ok) throw std::runtime_error(list + ": cannot open");
  std::vector<host::UrdfChain> chains;
  std::string line;
  int lineNo = 0;
  while (std::getline(lines, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, base, tip, extra;
    if (!(fields >> name >> base >> tip) || (fields >> extra)) {
      throw std::runtime_error(list + ":" + std::to_string(lineNo) + ": expected 'name base tip'");
    }
    chains.push_back(host::extractChain(model, base, tip, name));
  }
  return chains;
}

// "LINK=OBJ" -> the measured sole.
host::UrdfSole readSole(const host::UrdfModel& model, const std::string& arg, const char* option) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) {
    throw std::runtime_error(std::string(option) + " needs LINK=OBJ, got '" + arg + "'");
  }
  return host::measureSole(model, arg.substr(0, eq), arg.substr(eq + 1));
}

// Writes `text` to `path`, or with --check compares; returns the exit code.
int emit(const Options& o, const std::string& path, const std::string& text, const std::string& what) {
  if (o.check) {
    bool ok = false;
    const std::string current = readFile(path, &ok);
    if (!ok || current != text) {
      std::fprintf(stderr, "%s is stale: it differs from what urdf_chain_gen generates from %s.\n"
                   "Regenerate with the regen_control_chains target.\n", path.c_str(), o.urdf.c_str());
      return 1;
    }
    std::printf("%s is current (%s)\n", path.c_str(), what.c_str());
    return 0;
  }
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot write");
  std::printf("wrote %s (%s)\n", path.c_str(), what.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parseArgs(argc, argv, o)) return usage();
  try {
    const host::UrdfModel model = host::loadUrdfFile(o.urdf);
    int rc = 0;
    if (!o.out.empty()) {
      const std::vector<host::UrdfChain> chains = readChainList(model, o.chains);
      rc |= emit(o, o.out, host::generateChainHeader(chains, o.urdf, o.chains),
                 std::to_string(chains.size()) + " chains");
    }
    if (!o.modelOut.empty()) {
      const host::UrdfSole left = readSole(model, o.soleLeft, "--sole-left");
      const host::UrdfSole right = readSole(model, o.soleRight, "--sole-right");
      rc |= emit(o, o.modelOut, host::generateModelHeader(model, o.model, left, right, o.urdf),
                 std::to_string(model.links.size()) + " links, " + std::to_string(model.joints.size()) + " joints");
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "urdf_chain_gen: %s\n", e.what());
    return 1;
  }
}
