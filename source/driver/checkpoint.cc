// Checkpoint and restart (doc/robustness.md, "Restarts"). The layout of a
// checkpoint: /scene (the parameters, the folder of the scene file, the
// mesh hash, sizes, the identity of bodies and contributors), /state (the
// nodal arrays, time, step), /simulation (time step, energy balance
// reference, start positions), /output (the run control and the output
// writers), /constraints and /contributors/<name>. Every part is saved and
// loaded by one function (transfer_*, RunControl::transfer,
// RunOutputs::transfer, KinematicConstraints::transfer and the
// contributors' ForceContributor::transfer), so that what a checkpoint
// holds and what a restart reads are one list.
#include "outputs.h"
#include "simulation_impl.h"

#include <filesystem>
#include <sstream>

namespace fdem
{
  namespace
  {
    // ": line '<a>' in the checkpoint, '<b>' in the scene" for the first
    // line in which two identities differ.
    std::string
    first_difference(const std::string &a, const std::string &b)
    {
      std::istringstream ia(a), ib(b);
      std::string        la, lb;
      for (;;)
        {
          const bool ga = static_cast<bool>(std::getline(ia, la));
          const bool gb = static_cast<bool>(std::getline(ib, lb));
          if (!ga && !gb)
            return "";
          if (!ga)
            la = "(nothing)";
          if (!gb)
            lb = "(nothing)";
          if (la != lb || !ga || !gb)
            return ": '" + la + "' in the checkpoint, '" + lb +
                   "' in the scene";
        }
    }
  } // namespace

  std::string
  Simulation::Impl::scene_identity() const
  {
    std::string id;
    for (const auto &b : bodies)
      id += "body " + b->parameters.name + " kind " +
            std::to_string(static_cast<int>(b->parameters.kind)) + " nodes " +
            std::to_string(b->n_nodes) + " cells " +
            std::to_string(b->triangulation.n_active_cells()) + "\n";
    for (const auto &w : prm.contact.walls)
      id += "rigid wall " + w.name + "\n";
    for (const auto *c : integrator.contributors)
      id += "contributor " + c->name() + "\n";
    return id;
  }

  void
  Simulation::Impl::transfer_state(const CheckpointGroup &g, const bool loading)
  {
    transfer(g, loading, "time", s.time);
    transfer(g, loading, "step", s.step);
    transfer(g, loading, "x", s.x);
    transfer(g, loading, "y", s.y);
    transfer(g, loading, "vx", s.vx);
    transfer(g, loading, "vy", s.vy);
    transfer(g, loading, "fx", s.fx);
    transfer(g, loading, "fy", s.fy);
  }

  void
  Simulation::Impl::transfer_balance(const CheckpointGroup &g,
                                     const bool             loading)
  {
    transfer(g, loading, "time step", dt);
    transfer(g, loading, "stable time step", dt_stable);
    transfer(g, loading, "energy0", energy0);
    transfer(g, loading, "energy scale", energy_scale);
    transfer(g, loading, "x_start", x_start);
    transfer(g, loading, "y_start", y_start);
    // The inertia of the run: the selective mass scaling's masses (a
    // checkpoint written before it had the physical ones, set up anew).
    if (!loading || g.exists("mass"))
      {
        transfer(g, loading, "mass", s.mass);
        if (loading && s.mass.size() == s.n_nodes())
          for (std::size_t i = 0; i < s.n_nodes(); ++i)
            s.inv_mass[i] = 1 / s.mass[i];
      }
  }

  void
  Simulation::save_checkpoint(const std::string &file)
  {
    auto       &m = *impl;
    const auto &s = m.s;
    auto        f = CheckpointFile::create(file);
    {
      const auto g = f.root().group("scene");
      g.write("format", 1ul);
      g.write("parameters", m.prm.text);
      g.write("scene file", m.prm.file);
      g.write(
        "base directory",
        std::filesystem::absolute(m.prm.base_dir).lexically_normal().string());
      g.write("mesh hash", m.mesh_hash);
      g.write("n_nodes", static_cast<unsigned long>(s.n_nodes()));
      g.write("identity", m.scene_identity());
      std::vector<unsigned int> seeds;
      for (const auto &b : m.prm.bodies)
        seeds.push_back(b.fracture.seed);
      g.write("random seeds", seeds);
    }
    m.transfer_state(f.root().group("state"), false);
    m.transfer_balance(f.root().group("simulation"), false);
    {
      const auto g = f.root().group("output");
      m.control.transfer(g, false, m.in_run);
      m.outputs->transfer(g, false, m.output_directory(), m.in_run, file);
    }
    m.constraints.transfer(f.root().group("constraints"), false);
    {
      const auto g = f.root().group("contributors");
      for (auto *c : m.integrator.contributors)
        c->transfer(g.group(c->name()), false);
    }
    f.commit();
  }

  namespace
  {
    // The mesh file, the node count and the identity of the scene (bodies
    // by name, order, kind and size, and the force contributors) are those
    // of the checkpoint: a scene that differs in any of them would read the
    // arrays of another layout.
    void
    check_scene(const CheckpointGroup  &g,
                const Simulation::Impl &m,
                const std::string      &file)
    {
      std::string   hash;
      unsigned long n = 0;
      g.read("mesh hash", hash);
      g.read("n_nodes", n);
      const std::string  mesh = m.prm.resolve(m.prm.scene.mesh_file);
      const std::string &now  = m.mesh_hash;
      if (hash != now)
        throw InputError(
          file + ": the mesh file " + mesh +
          " has changed since the checkpoint was written (hash " + hash +
          ", now " + now + "); a restart needs the mesh of the run");
      if (n != m.s.n_nodes())
        throw InputError(file + ": the checkpoint has " + std::to_string(n) +
                         " nodes, the scene " + std::to_string(m.s.n_nodes()));
      std::string identity;
      g.read("identity", identity);
      const std::string here = m.scene_identity();
      if (identity != here)
        throw InputError(file + ": the scene does not match the checkpoint" +
                         first_difference(identity, here) +
                         "; a restart needs the bodies (names, order, kinds) "
                         "and force contributors of the run");
    }
  } // namespace

  void
  Simulation::load_checkpoint(const std::string &file)
  {
    auto      &m = *impl;
    auto      &s = m.s;
    const auto f = CheckpointFile::open(file);
    check_scene(f.root().group("scene"), m, file);
    m.transfer_state(f.root().group("state"), true);
    m.transfer_balance(f.root().group("simulation"), true);
    {
      const auto g = f.root().group("output");
      m.control.transfer(g, true, false);
      m.outputs->transfer(g, true, m.output_directory(), false, file);
    }
    m.constraints.transfer(f.root().group("constraints"), true);
    const auto g = f.root().group("contributors");
    for (auto *c : m.integrator.contributors)
      {
        if (!g.exists(c->name()))
          throw InputError(file + ": the checkpoint has no state of the " +
                           c->name() + " of this scene (set up differently?)");
        c->transfer(g.group(c->name()), true);
      }
    for (const auto *v : {&s.x,
                          &s.y,
                          &s.vx,
                          &s.vy,
                          &s.fx,
                          &s.fy,
                          &s.mass,
                          &m.x_start,
                          &m.y_start})
      if (v->size() != s.n_nodes())
        throw InputError(file + ": the nodal arrays of the checkpoint do "
                                "not match the scene");
    // The free surfaces of the cracks come with the contact search's
    // state; fragments follow from the broken interfaces when asked.
    m.cracks.topology = m.interfaces.topology_version();
    m.cracks.n_handed = m.interfaces.n_broken();
    m.hand_fragments_to_contact();
    m.integrator.forget_level();
    m.initialized = true;
  }
} // namespace fdem
