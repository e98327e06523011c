// The public face of the library: a scene set up from its parameters
// (the stages of scene_bodies.cc, scene_boundaries.cc, scene_contact.cc),
// and what tests and tools ask of it. The stages of a run are the other
// files of this folder (doc/architecture.md, "A run").
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include "outputs.h"
#include "simulation_impl.h"

#include <limits>

namespace fdem
{
  namespace
  {
    // The cell of a body whose reference centre is nearest to (X, Y).
    unsigned int
    nearest_cell(const Body &body, const double X, const double Y)
    {
      unsigned int best = 0;
      double       d2   = std::numeric_limits<double>::max();
      for (const auto &cell : body.triangulation.active_cell_iterators())
        {
          const double d =
            cell->center().distance_square(dealii::Point<2>(X, Y));
          if (d < d2)
            {
              d2   = d;
              best = cell->active_cell_index();
            }
        }
      return best;
    }
  } // namespace

  namespace
  {
    // The set-up of a scene (the mesh, deal.II's triangulations and
    // FEValues, the lumped masses) on one thread. With more, deal.II's
    // set-up gave the same nodes but lumped masses that differ in the last
    // bit at a few of them (6 of the planar slide's 5,944 nodes, at its
    // bottom), so that `--threads 2` and `--threads 1` runs parted after
    // 9,000 steps, though every step is the same for any thread count
    // (tests/core/threads_determinism sets up on one thread for that
    // reason). The step, from the stable step estimate on, runs on the
    // threads asked for.
    std::unique_ptr<Simulation::Impl>
    set_up_on_one_thread(const Parameters &parameters)
    {
      struct OneThread
      {
        const unsigned int threads = dealii::MultithreadInfo::n_threads();
        OneThread()
        {
          dealii::MultithreadInfo::set_thread_limit(1);
        }
        ~OneThread()
        {
          dealii::MultithreadInfo::set_thread_limit(threads);
        }
      } one;
      return std::make_unique<Simulation::Impl>(parameters);
    }
  } // namespace

  Simulation::Simulation(const Parameters &parameters)
      : impl(set_up_on_one_thread(parameters))
  {
    impl->owner = this;
  }

  Simulation::~Simulation() = default;

  void
  Simulation::advance(const unsigned long n_steps)
  {
    if (!impl->initialized)
      initialize();
    for (unsigned long k = 0; k < n_steps; ++k)
      impl->step(impl->dt, k + 1 == n_steps);
  }

  const Parameters &
  Simulation::parameters() const
  {
    return impl->prm;
  }

  NodalState &
  Simulation::state()
  {
    return impl->s;
  }

  double
  Simulation::time_step() const
  {
    return impl->dt;
  }

  double
  Simulation::stable_time_step() const
  {
    return impl->dt_stable;
  }

  std::vector<std::pair<std::string, double>>
  Simulation::joint_values() const
  {
    std::vector<std::pair<std::string, double>> out;
    for (const auto *c : impl->integrator.contributors)
      c->joint_values(impl->s, out);
    return out;
  }

  double
  Simulation::largest_joint_slip() const
  {
    static const std::string suffix = " max slip";
    double                   slip   = 0;
    for (const auto &[what, value] : joint_values())
      if (what.size() > suffix.size() &&
          what.compare(what.size() - suffix.size(), suffix.size(), suffix) == 0)
        slip = std::max(slip, value);
    return slip;
  }

  const PotentialContactForce &
  Simulation::contact() const
  {
    return impl->contact;
  }

  unsigned int
  Simulation::n_cells() const
  {
    return impl->continuum.n_cells();
  }

  unsigned int
  Simulation::n_bodies() const
  {
    return impl->bodies.size();
  }

  unsigned int
  Simulation::n_interfaces() const
  {
    return impl->interfaces.n_interfaces();
  }

  double
  Simulation::lumped_mass(const unsigned int b) const
  {
    double      m    = 0;
    const auto &body = *impl->bodies.at(b);
    for (unsigned int k = 0; k < body.n_nodes; ++k)
      m += impl->s.mass[body.first_node + k];
    return m;
  }

  double
  Simulation::body_mass(const unsigned int b) const
  {
    const auto &body = *impl->bodies.at(b);
    double      area = 0;
    for (const auto &cell : body.triangulation.active_cell_iterators())
      area += cell->measure();
    return area * body.parameters.material.density;
  }

  unsigned int
  Simulation::body_index(const std::string &name) const
  {
    for (const auto &b : impl->bodies)
      if (b->parameters.name == name)
        return b->index;
    throw InputError("no body named '" + name + "'");
  }

  unsigned int
  Simulation::nearest_node(const double X, const double Y, const int body) const
  {
    return impl->nearest_node(X, Y, body);
  }

  std::array<double, 4>
  Simulation::stress_near(const double       X,
                          const double       Y,
                          const unsigned int b) const
  {
    return impl->continuum.cell_stress(
      impl->s, b)[nearest_cell(*impl->bodies.at(b), X, Y)];
  }

  std::vector<unsigned int>
  Simulation::cell_nodes_near(const double       X,
                              const double       Y,
                              const unsigned int b) const
  {
    const auto               &body = *impl->bodies.at(b);
    const unsigned int        best = nearest_cell(body, X, Y);
    std::vector<unsigned int> nodes;
    for (const unsigned int k : body.cell_nodes[best])
      nodes.push_back(body.first_node + k);
    return nodes;
  }

  double
  Simulation::min_jacobian() const
  {
    unsigned int b, c;
    return impl->continuum.min_jacobian(impl->s, b, c);
  }

  const CohesiveInterfaces &
  Simulation::cohesive_interfaces() const
  {
    return impl->interfaces;
  }

  const Fragments &
  Simulation::fragments()
  {
    impl->fragments.update(impl->interfaces);
    return impl->fragments;
  }

  std::string
  Simulation::checkpoint_file() const
  {
    return impl->output_directory() + "/checkpoint.h5";
  }
} // namespace fdem
