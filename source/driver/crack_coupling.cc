// The crack hand-over, the one coupling between the fracture of the
// cohesive interfaces and the contact: after a step in which interfaces
// broke, their faces become contact surfaces (ContactSearch::open_faces),
// the cells on either side contact each other once they belong to
// different fragments, and the contact's damping in the fragments' rigid
// motion gets the new fragments.
#include "simulation_impl.h"

#include <cmath>
#include <cstdint>
#include <limits>

namespace fdem
{
  void
  Simulation::Impl::step(const double dt, const bool keep_level)
  {
    integrator.step(s, dt, keep_level);
    // A NaN or Inf stops the run in the step it appears, with the full
    // checks' message (what, which node, where), before the next step's
    // contact search casts the positions to grid cells.
    if (!integrator.state_finite())
      {
        owner->check_health();
        throw RunError(
          "NaN or Inf in the positions at t = " + std::to_string(s.time) +
          " s (step " + std::to_string(s.step) + ")");
      }
    if (interfaces.topology_version() != cracks.topology)
      update_crack_surfaces();
  }

  void
  Simulation::Impl::update_crack_surfaces()
  {
    cracks.topology = interfaces.topology_version();
    if (!prm.contact.enabled)
      return;
    fragments.update(interfaces);
    // The faces of the interfaces broken since the last call, on both
    // sides: they become contact surfaces, and the cells on either side
    // contact each other once they belong to different fragments.
    const auto &broken = interfaces.broken_interfaces();
    std::vector<std::vector<std::pair<unsigned int, unsigned int>>> faces(
      bodies.size());
    for (; cracks.n_handed < broken.size(); ++cracks.n_handed)
      {
        const auto &loc = interfaces.location(broken[cracks.n_handed]);
        faces[loc.body].emplace_back(loc.cell_a, loc.face_a);
        faces[loc.body].emplace_back(loc.cell_b, loc.face_b);
      }
    for (const auto &b : bodies)
      if (b->fracturable && !faces[b->index].empty())
        contact.search().open_faces(b->index,
                                    faces[b->index],
                                    contact_groups(
                                      fragments.cell_fragments(b->index)));
    if (fragments.n_fragments() != cracks.n_fragments)
      hand_fragments_to_contact();
  }

  void
  Simulation::Impl::hand_fragments_to_contact()
  {
    if (!prm.contact.enabled)
      return;
    fragments.update(interfaces);
    // A fragment's label is its first cell over the scene: it stays with
    // the part that keeps that cell when pieces break off.
    std::vector<std::uint32_t> label(fragments.n_fragments(),
                                     std::numeric_limits<std::uint32_t>::max());
    std::uint32_t              offset = 0;
    for (const auto &b : bodies)
      {
        const auto &cf = fragments.cell_fragments(b->index);
        for (std::uint32_t c = 0; c < cf.size(); ++c)
          label[cf[c]] = std::min(label[cf[c]], offset + c);
        offset += cf.size();
      }
    std::vector<std::uint32_t> node_label(s.n_nodes());
    for (std::size_t i = 0; i < s.n_nodes(); ++i)
      node_label[i] = label[fragments.node_fragment(i)];
    std::vector<bool> supported(s.n_nodes(), false);
    for (const auto &e : constraints.entries())
      supported[e.node] = true;
    std::vector<NodalDamping> dashpots;
    absorbing.nodal_damping(dashpots);
    for (const auto &d : dashpots)
      supported[d.node] = true;
    std::vector<double> cs(s.n_nodes(), 0.), xi(s.n_nodes(), 0.);
    for (const auto &b : bodies)
      for (unsigned int i = b->first_node; i < b->first_node + b->n_nodes; ++i)
        {
          const auto &mat = b->parameters.material;
          cs[i]           = std::sqrt(mat.lame_mu() / mat.density);
          xi[i]           = b->parameters.vibration_damping_ratio;
        }
    cracks.n_fragments = fragments.n_fragments();
    free_fragments.set(node_label, supported, s.X, s.Y, cs);
    contact.set_fragments(free_fragments);
    vibration.set_fragments(free_fragments, xi);
    vibration.set_exempt(&contact.impacting_fragments());
  }

} // namespace fdem
