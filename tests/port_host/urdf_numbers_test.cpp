// port/host/urdf_chain: numbers a robot cannot have are refused when read,
// naming the joint (found by urdf_fuzz: an origin of 2e49 m built a chain
// whose pose at q = 0 was infinite).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "port/host/urdf_chain.hpp"

namespace namo::port::host {
namespace {

std::string arm(const std::string& origin) {
  return R"(<robot name="arm"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
      <origin xyz=")" + origin + R"(" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint></robot>)";
}

std::string errorOf(const std::string& xml) {
  try {
    (void)parseUrdfText(xml, "arm.urdf");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfNumbers, OrdinaryValuesAndSpacesAreRead) {
  const UrdfModel m = parseUrdfText(arm(" 0.1 0 1e-3 "), "arm.urdf");
  ASSERT_EQ(m.joints.size(), 1u);
  EXPECT_EQ(m.joints[0].xyz_m[0], 0.1);
  EXPECT_EQ(m.joints[0].xyz_m[2], 1e-3);
}

TEST(UrdfNumbers, HugeValuesAndTrailingGarbageAreRefused) {
  EXPECT_NE(errorOf(arm("0 0 2e49")).find("arm.urdf: '2e49' in joint 'j' origin xyz is out of range (|value| <= 1e6)"),
            std::string::npos)
      << errorOf(arm("0 0 2e49"));
  EXPECT_NE(errorOf(arm("0 0 1.5m")).find("bad number '1.5m'"), std::string::npos) << errorOf(arm("0 0 1.5m"));
  EXPECT_NE(errorOf(arm("0 0 nan")).find("bad number"), std::string::npos);
}

}  // namespace
}  // namespace namo::port::host
