#ifndef fdem_discrete_joint_bonds_h
#define fdem_discrete_joint_bonds_h

#include <fdem/base/checkpoint.h>
#include <fdem/base/nodal_state.h>
#include <fdem/discrete/contact_search.h>
#include <fdem/discrete/joint_shear_law.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace fdem
{
  // A joint between two owners of the contact (bodies or walls): its
  // name, shear law, the owners (a < b) and the edges drawn on it.
  struct ContactJoint
  {
    std::string                                     name;
    JointShearLaw                                   law;
    unsigned int                                    owner_a, owner_b;
    std::set<std::pair<unsigned int, unsigned int>> edges;
  };

  // Bonds of joints with a tensile strength: a node of the first side
  // and the node of the second side at the same reference point, its
  // share L of the joint's length and the joint's normal n (from the
  // first side to the second). An intact bond pulls the two nodes
  // together with p_t L o when they open by o = (x_b - x_a).n > 0, and
  // breaks for good when p_t o reaches the tensile strength.
  struct JointBond
  {
    unsigned int joint, a, b;
    double       length;
    double       n[2];
    bool         intact = true;
  };

  // The bonds of all joints of PotentialContactForce, which calls these
  // at fixed places of its step (their order in the sums is part of the
  // results).
  class JointBonds
  {
  public:
    bool
    built() const
    {
      return built_;
    }
    // Once, from the contact triangles at the first step.
    void
    build(const NodalState                           &s,
          const std::vector<ContactSearch::Triangle> &tris,
          const std::vector<ContactJoint>            &joints);
    void
    add_forces(NodalState &s, const std::vector<ContactJoint> &joints) const;
    // Breaks the bonds whose tensile stress reached the strength; their
    // elastic energy is added to `dissipated`, bond by bond.
    void
    end_step(const NodalState                &s,
             const std::vector<ContactJoint> &joints,
             double                          &dissipated);
    // Adds the elastic energy of the open intact bonds to E, bond by bond.
    void
    add_energy(const NodalState                &s,
               const std::vector<ContactJoint> &joints,
               double                          &E) const;

    const std::vector<JointBond> &
    bonds() const
    {
      return bonds_;
    }

    // Throws InputError if the normals do not match the bonds.
    void
    transfer(const CheckpointGroup &g, bool loading);

  private:
    std::vector<JointBond> bonds_;
    bool                   built_ = false;
  };
} // namespace fdem

#endif
