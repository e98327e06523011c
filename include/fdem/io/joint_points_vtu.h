#ifndef fdem_io_joint_points_vtu_h
#define fdem_io_joint_points_vtu_h

#include <fdem/base/nodal_state.h>
#include <fdem/discrete/potential_contact_force.h>

#include <string>

namespace fdem
{
  // The joint points of a contact as a VTK unstructured grid (ASCII VTU):
  // one vertex at the middle of each joint edge, with its joint, shear
  // displacement [m], shear and normal stress [Pa] and whether it is in
  // contact.
  std::string
  joint_points_vtu(const PotentialContactForce &contact, const NodalState &s);
} // namespace fdem

#endif
