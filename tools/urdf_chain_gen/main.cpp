// urdf_chain_gen: writes the constexpr kinematic chains of core/control from
// a URDF (read by port/host/urdf_chain, the same code the `namo fk`/`namo ik`
// commands use).
//
//   urdf_chain_gen --urdf data/robots/jvrc1/jvrc1.urdf
//                  --chains tools/urdf_chain_gen/jvrc1_chains.txt
//                  --out core/control/generated/jvrc1_chains.hpp [--check]
//
// --check writes nothing; it exits 1 when --out differs from what would be
// written (the staleness test), 0 when identical. Paths are written into the
// header as given, so run it from the repository root with relative paths.
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "port/host/urdf_chain.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: urdf_chain_gen --urdf FILE --chains LIST --out HEADER [--check]\n");
  return 2;
}

std::string readFile(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  *ok = static_cast<bool>(in);
  std::ostringstream s;
  if (*ok) s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf, list, out;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") {
      check = true;
    } else if ((a == "--urdf" || a == "--chains" || a == "--out") && i + 1 < argc) {
      (a == "--urdf" ? urdf : a == "--chains" ? list : out) = argv[++i];
    } else {
      return usage();
    }
  }
  if (urdf.empty() || list.empty() || out.empty()) return usage();
  try {
    const namo::port::host::UrdfModel model = namo::port::host::loadUrdfFile(urdf);
    bool ok = false;
    std::istringstream lines(readFile(list, &ok));
    if (!ok) throw std::runtime_error(list + ": cannot open");
    std::vector<namo::port::host::UrdfChain> chains;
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
      chains.push_back(namo::port::host::extractChain(model, base, tip, name));
    }
    const std::string text = namo::port::host::generateChainHeader(chains, urdf, list);
    if (check) {
      const std::string current = readFile(out, &ok);
      if (!ok || current != text) {
        std::fprintf(stderr, "%s is stale: it differs from what urdf_chain_gen generates from %s and %s.\n"
                     "Regenerate with the regen_control_chains target.\n",
                     out.c_str(), urdf.c_str(), list.c_str());
        return 1;
      }
      std::printf("%s is current (%zu chains)\n", out.c_str(), chains.size());
      return 0;
    }
    std::ofstream o(out, std::ios::binary);
    o << text;
    if (!o) throw std::runtime_error(out + ": cannot write");
    std::printf("wrote %s (%zu chains)\n", out.c_str(), chains.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "urdf_chain_gen: %s\n", e.what());
    return 1;
  }
  return 0;
}
