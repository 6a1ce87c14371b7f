#include "dem/contact_mass.h"

namespace dem {
namespace {

double inverse_mass_along(const ContactBody& body, const Vec3& direction) {
  // (r x u) in the principal frame, where I^-1 is diagonal
  const Vec3 arm = body.orientation.conjugate() * body.lever_m.cross(direction);
  return body.inverse_mass_1_kg + arm.cwiseProduct(arm).dot(body.inverse_inertia_1_kg_m2);
}

}  // namespace

double effective_mass_kg(const ContactBody& a, const ContactBody& b, const Vec3& direction) {
  return 1.0 / (inverse_mass_along(a, direction) + inverse_mass_along(b, direction));
}

}  // namespace dem
