// The effective mass of a contact (src/dem/contact_mass.h) against closed forms.
#include <gtest/gtest.h>

#include "dem/contact_mass.h"

namespace dem {
namespace {

// a uniform box of mass m and edges lx, ly, lz: principal moments m (b^2 + c^2) / 12
Vec3 box_inverse_inertia(double m, double lx, double ly, double lz) {
  return Vec3(12.0 / (m * (ly * ly + lz * lz)), 12.0 / (m * (lx * lx + lz * lz)), 12.0 / (m * (lx * lx + ly * ly)));
}

TEST(ContactMass, ASlenderBarStruckAtItsEndAcrossItsAxis) {
  // struck across its axis at distance r = L/2: 1/m_u = 1/m + r^2 / I with I = m (L^2 + w^2) / 12,
  // so m_u = m / (1 + 3 L^2 / (L^2 + w^2)): close to m/4 for a slender bar
  const double m = 0.2, length = 0.3, width = 0.01;
  const Quat turn(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));  // any pose: the same answer
  const ContactBody bar{1.0 / m, turn * Vec3(0.5 * length, 0, 0), turn, box_inverse_inertia(m, length, width, width)};
  const double expected = m / (1.0 + 3.0 * length * length / (length * length + width * width));
  EXPECT_NEAR(effective_mass_kg(bar, ContactBody{}, turn * Vec3(0, 0, 1)), expected, 1e-12 * m);
  EXPECT_NEAR(effective_mass_kg(bar, ContactBody{}, turn * Vec3(0, 1, 0)), expected, 1e-12 * m);
  // along its axis the impulse passes through the centroid: the whole mass
  EXPECT_NEAR(effective_mass_kg(bar, ContactBody{}, turn * Vec3(1, 0, 0)), m, 1e-12 * m);
}

TEST(ContactMass, TwoBodiesAddTheirInverseMasses) {
  // struck through their centroids, two free bodies act as m_a m_b / (m_a + m_b)
  const ContactBody a{1.0 / 2.0, Vec3(0, 0, 0.1), Quat::Identity(), Vec3(10, 20, 30)};
  const ContactBody b{1.0 / 3.0, Vec3(0, 0, -0.2), Quat::Identity(), Vec3(5, 5, 5)};
  EXPECT_NEAR(effective_mass_kg(a, b, Vec3(0, 0, 1)), 2.0 * 3.0 / 5.0, 1e-12);
  // off the line of centres each adds its r^2 / I about the axis r x u
  const ContactBody c{1.0 / 2.0, Vec3(0.1, 0, 0), Quat::Identity(), Vec3(10, 20, 30)};  // r x z = -0.1 y
  EXPECT_NEAR(effective_mass_kg(c, b, Vec3(0, 0, 1)), 1.0 / (0.5 + 0.01 * 20 + 1.0 / 3.0), 1e-12);
}

}  // namespace
}  // namespace dem
