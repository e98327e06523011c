#include <deal.II/base/utilities.h>

#include <fdem/io/crack_writer.h>
#include <fdem/io/energy_log.h>
#include <fdem/io/fragment_logs.h>
#include <fdem/io/joint_points_vtu.h>
#include <fdem/io/output_file.h>
#include <fdem/io/snapshot_writer.h>
#include <fdem/io/wall_log.h>

#include "outputs.h"
#include "simulation_impl.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace fdem
{
  using Records = std::vector<std::pair<double, std::string>>;

  // A writer that writes with every CSV row or with every snapshot.
  template <OutputWriter::When when_>
  class OutputAt : public OutputWriter
  {
  public:
    When
    when() const override
    {
      return when_;
    }
  };

  namespace
  {
    // energy.csv: the energy balance and the contributors' series.
    class EnergyOutput : public OutputAt<OutputWriter::When::series>
    {
    public:
      void
      open(const Simulation::Impl &,
           const std::string &dir,
           const bool         resumed) override
      {
        log    = std::make_unique<EnergyLog>(dir + "/energy.csv", resumed);
        opened = true;
      }
      void
      write(Simulation::Impl &m, bool) override
      {
        std::vector<EnergyTerm> terms;
        const double            err = m.balance_error(terms);
        std::vector<std::pair<std::string, double>> series;
        for (const auto *c : m.integrator.contributors)
          c->series(series);
        log->write(m.s.time,
                   m.s.step,
                   m.integrator.kinetic_energy(m.s),
                   terms,
                   err,
                   series);
      }
      std::vector<std::string>
      series_files() const override
      {
        return {"energy.csv"};
      }

      void
      close() override
      {
        log.reset();
      }

    private:
      std::unique_ptr<EnergyLog> log;
    };
  } // namespace

  // fragments.csv and trajectories.csv, and the kinetic energy of the
  // moving mass of a run-out (the fracturable bodies, if any) for the
  // run control's stop.
  class FragmentOutput : public OutputAt<OutputWriter::When::series>
  {
  public:
    void
    open(const Simulation::Impl &m,
         const std::string      &dir,
         const bool              resumed) override
    {
      body_masses.clear();
      fracturable.clear();
      for (const auto &b : m.bodies)
        {
          double mass = 0;
          for (unsigned int k = 0; k < b->n_nodes; ++k)
            mass += m.s.mass[b->first_node + k];
          body_masses.push_back(mass);
          fracturable.push_back(b->fracturable);
        }
      fragment_log =
        std::make_unique<FragmentLog>(dir + "/fragments.csv", resumed);
      trajectory_log =
        std::make_unique<TrajectoryLog>(dir + "/trajectories.csv", resumed);
      moving_kinetic = 0;
      opened         = true;
    }
    void
    write(Simulation::Impl &m, bool) override
    {
      m.fragments.update(m.interfaces);
      const auto fragments = m.fragments.compute(m.s);
      moving_kinetic       = 0;
      bool any             = false;
      for (const auto &f : fragments)
        if (fracturable[f.body])
          {
            moving_kinetic += f.kinetic;
            any = true;
          }
      if (!any)
        moving_kinetic = m.integrator.kinetic_energy(m.s);
      fragment_log->write(m.s.time, m.s.step, fragments, body_masses);
      trajectory_log->write(m.s.time, fragments, fracturable);
    }
    std::vector<std::string>
    series_files() const override
    {
      return {"fragments.csv", "trajectories.csv"};
    }

    double moving_kinetic = 0;

    void
    close() override
    {
      fragment_log.reset();
      trajectory_log.reset();
    }

  private:
    std::vector<double>            body_masses;
    std::vector<bool>              fracturable;
    std::unique_ptr<FragmentLog>   fragment_log;
    std::unique_ptr<TrajectoryLog> trajectory_log;
  };

  namespace
  {
    // walls.csv: the loads on the rigid walls.
    class WallOutput : public OutputAt<OutputWriter::When::series>
    {
    public:
      void
      open(const Simulation::Impl &m,
           const std::string      &dir,
           const bool              resumed) override
      {
        std::vector<std::string> names;
        for (const auto &w : m.prm.contact.walls)
          names.push_back(w.name);
        log    = std::make_unique<WallLog>(dir + "/walls.csv", names, resumed);
        opened = true;
      }
      void
      write(Simulation::Impl &m, bool) override
      {
        std::vector<std::array<double, 5>> loads;
        for (unsigned int w = 0; w < m.prm.contact.walls.size(); ++w)
          {
            const auto &l = m.contact.wall_loads()[m.bodies.size() + w];
            loads.push_back({{l.fx, l.fy, l.impulse_x, l.impulse_y, l.energy}});
          }
        log->write(m.s.time, loads);
      }
      std::vector<std::string>
      series_files() const override
      {
        return {"walls.csv"};
      }

      void
      close() override
      {
        log.reset();
      }

    private:
      std::unique_ptr<WallLog> log;
    };

    // probes.csv: velocity and acceleration of the nodes nearest to the
    // 'Probes' points at the integer time level t_n between the two half
    // steps kept by the last step, v(t_n) = (v(n-1/2) + v(n+1/2))/2,
    // a(t_n) = (v(n+1/2) - v(n-1/2))/dt.
    class ProbeOutput : public OutputAt<OutputWriter::When::series>
    {
    public:
      void
      open(const Simulation::Impl &m,
           const std::string      &dir,
           const bool              resumed) override
      {
        file = CsvFile(dir + "/probes.csv", resumed);
        if (!resumed)
          {
            std::string header = "time";
            for (const auto &name : m.prm.probes.names)
              header += "," + name + "_vx," + name + "_vy," + name + "_ax," +
                        name + "_ay";
            file.write(header + "\n");
          }
        opened = true;
      }
      void
      write(Simulation::Impl &m, const bool at_start) override
      {
        if (at_start || !m.integrator.has_old_velocities())
          return;
        const auto &s  = m.s;
        const auto &ox = m.integrator.old_vx(), &oy = m.integrator.old_vy();
        char        buf[128];
        std::snprintf(buf, sizeof(buf), "%.9g", s.time - m.dt);
        std::string row = buf;
        for (const unsigned int i : m.probe_nodes)
          {
            std::snprintf(buf,
                          sizeof(buf),
                          ",%.9g,%.9g,%.9g,%.9g",
                          0.5 * (ox[i] + s.vx[i]),
                          0.5 * (oy[i] + s.vy[i]),
                          (s.vx[i] - ox[i]) / m.dt,
                          (s.vy[i] - oy[i]) / m.dt);
            row += buf;
          }
        file.write(row + "\n");
      }
      std::vector<std::string>
      series_files() const override
      {
        return {"probes.csv"};
      }

      void
      close() override
      {
        file = CsvFile();
      }

    private:
      CsvFile file;
    };

    // relaxation.csv: how the dynamic relaxation of the initial state
    // converged (the unbalanced-force history a slope engineer checks
    // before trusting the initial stresses). Written once, when a new run
    // opens its outputs; a restart leaves it as it is.
    class RelaxationOutput : public OutputAt<OutputWriter::When::series>
    {
    public:
      void
      open(const Simulation::Impl &m,
           const std::string      &dir,
           const bool              resumed) override
      {
        opened = true;
        if (resumed || m.relaxation_history.empty())
          return;
        std::string text = "step,unbalanced force ratio,kinetic energy,stage\n";
        char        row[96];
        for (const auto &r : m.relaxation_history)
          {
            std::snprintf(row,
                          sizeof(row),
                          "%.0f,%.6e,%.6e,%.0f\n",
                          r[0],
                          r[1],
                          r[2],
                          r[3]);
            text += row;
          }
        write_whole_file(dir + "/relaxation.csv", text);
      }
      void
      write(Simulation::Impl &, bool) override
      {
      }
    };

    // joints.csv: the contributors' joint values (slip and stresses of
    // each joint), once there are any.
    class JointSeriesOutput : public OutputAt<OutputWriter::When::series>
    {
    public:
      void
      open(const Simulation::Impl &,
           const std::string &dir,
           const bool         resumed) override
      {
        path = dir + "/joints.csv";
        file = CsvFile();
        if (resumed && std::filesystem::exists(path))
          file = CsvFile(path, true);
        opened = true;
      }
      void
      write(Simulation::Impl &m, bool) override
      {
        const auto values = m.owner->joint_values();
        if (values.empty())
          return;
        if (!file.is_open())
          {
            file               = CsvFile(path, false);
            std::string header = "time";
            for (const auto &v : values)
              header += "," + v.first;
            file.write(header + "\n");
          }
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%.9g", m.s.time);
        std::string row = buf;
        for (const auto &v : values)
          {
            std::snprintf(buf, sizeof(buf), ",%.9g", v.second);
            row += buf;
          }
        file.write(row + "\n");
      }
      std::vector<std::string>
      series_files() const override
      {
        if (file.is_open())
          return {"joints.csv"};
        return {};
      }

      void
      close() override
      {
        file = CsvFile();
      }

    private:
      std::string path;
      CsvFile     file;
    };

    // solution.pvd and its VTU/PVTU snapshots of the bodies.
    class SnapshotOutput : public OutputAt<OutputWriter::When::snapshot>
    {
    public:
      void
      open(const Simulation::Impl &m,
           const std::string      &dir,
           const bool              resumed) override
      {
        bodies.clear();
        for (const auto &b : m.bodies)
          bodies.push_back(b.get());
        writer = std::make_unique<SnapshotWriter>(dir);
        if (resumed)
          writer->restore(loaded);
        opened = true;
      }
      void
      write(Simulation::Impl &m, bool) override
      {
        m.fragments.update(m.interfaces);
        writer->write(
          m.s, bodies, m.continuum, m.x_start, m.y_start, &m.fragments);
      }
      void
      transfer(const CheckpointGroup &g, const bool loading) override
      {
        Records records = writer && !loading ? writer->written() : loaded;
        transfer_records(g.group("snapshots"), loading, records);
        if (loading)
          loaded = records;
      }

    private:
      std::vector<const Body *>       bodies;
      std::unique_ptr<SnapshotWriter> writer;
      Records                         loaded;
    };

    // cracks.pvd and its VTU files of the broken interfaces.
    class CrackOutput : public OutputAt<OutputWriter::When::snapshot>
    {
    public:
      void
      open(const Simulation::Impl &,
           const std::string &dir,
           const bool         resumed) override
      {
        writer = std::make_unique<CrackWriter>(dir);
        if (resumed)
          writer->restore(loaded);
        opened = true;
      }
      void
      write(Simulation::Impl &m, bool) override
      {
        if (m.interfaces.n_interfaces() > 0)
          writer->write(m.s, m.interfaces);
      }
      void
      transfer(const CheckpointGroup &g, const bool loading) override
      {
        Records records = writer && !loading ? writer->written() : loaded;
        transfer_records(g.group("cracks"), loading, records);
        if (loading)
          loaded = records;
      }

    private:
      std::unique_ptr<CrackWriter> writer;
      Records                      loaded;
    };

    // joints.pvd and its VTU files of the joint points (slip, stresses),
    // beside the snapshots.
    class JointPointOutput : public OutputAt<OutputWriter::When::snapshot>
    {
    public:
      void
      open(const Simulation::Impl &,
           const std::string &folder,
           const bool         resumed) override
      {
        dir     = folder;
        records = resumed ? loaded : Records();
        if (!records.empty())
          write_pvd_atomically(dir + "/joints.pvd", records);
        opened = true;
      }
      void
      write(Simulation::Impl &m, bool) override
      {
        if (m.contact.joint_points().empty())
          return;
        const std::string name =
          "joints_" + dealii::Utilities::int_to_string(records.size(), 4) +
          ".vtu";
        write_file_atomically(dir + "/" + name,
                              joint_points_vtu(m.contact, m.s));
        records.emplace_back(m.s.time, name);
        write_pvd_atomically(dir + "/joints.pvd", records);
      }
      void
      transfer(const CheckpointGroup &g, const bool loading) override
      {
        Records r = opened && !loading ? records : loaded;
        transfer_records(g.group("joints"), loading, r);
        if (loading)
          loaded = r;
      }

    private:
      std::string dir;
      Records     records, loaded;
    };
  } // namespace

  RunOutputs::RunOutputs(const Simulation::Impl &m)
  {
    writers.push_back(std::make_unique<SnapshotOutput>());
    writers.push_back(std::make_unique<CrackOutput>());
    writers.push_back(std::make_unique<JointPointOutput>());
    writers.push_back(std::make_unique<EnergyOutput>());
    auto fragments  = std::make_unique<FragmentOutput>();
    fragment_output = fragments.get();
    writers.push_back(std::move(fragments));
    if (m.prm.contact.enabled && !m.prm.contact.walls.empty())
      writers.push_back(std::make_unique<WallOutput>());
    if (!m.probe_nodes.empty())
      writers.push_back(std::make_unique<ProbeOutput>());
    writers.push_back(std::make_unique<JointSeriesOutput>());
    writers.push_back(std::make_unique<RelaxationOutput>());
  }

  void
  RunOutputs::open(const Simulation::Impl &m,
                   const std::string      &dir,
                   const bool              resumed)
  {
    // A restart continues the files of the checkpoint: rows written after
    // it are cut off, the PVD collections end at its last snapshot. A
    // series that is shorter than at the checkpoint, or whose rows up to it
    // differ, belongs to another run (a stale checkpoint beside the files
    // of a later one): refused rather than padded or mixed.
    if (resumed)
      {
        std::istringstream in(hashes);
        for (std::size_t k = 0; k < files.size(); ++k)
          {
            const std::string f = dir + "/" + files[k];
            std::string       hash;
            std::getline(in, hash);
            if (!std::filesystem::exists(f))
              throw InputError(f + ": missing; a restart continues the "
                                   "files of the run in the checkpoint's "
                                   "folder");
            if (prefix_hash(f, sizes[k]) != hash)
              throw InputError(
                f + ": its first " + std::to_string(sizes[k]) +
                " bytes are not those the checkpoint was written after (the "
                "file is shorter or was changed, e.g. by a later run into "
                "this folder): the checkpoint does not belong to these "
                "files; run the scene again");
          }
        for (std::size_t k = 0; k < files.size(); ++k)
          std::filesystem::resize_file(dir + "/" + files[k], sizes[k]);
      }
    for (auto &w : writers)
      w->open(m, dir, resumed);
  }

  void
  RunOutputs::close()
  {
    // The writers' files close with them; a writer keeps its records for
    // a checkpoint written after the run.
    for (auto &w : writers)
      w->close();
  }

  void
  RunOutputs::write(Simulation::Impl        &m,
                    const OutputWriter::When when,
                    const bool               at_start)
  {
    for (auto &w : writers)
      if (w->when() == when)
        w->write(m, at_start);
  }

  double
  RunOutputs::moving_kinetic() const
  {
    return fragment_output->moving_kinetic;
  }

  void
  RunOutputs::transfer(const CheckpointGroup &g,
                       const bool             loading,
                       const std::string     &dir,
                       const bool             in_run,
                       const std::string     &file)
  {
    if (!loading)
      {
        // The CSV series are appended row by row and flushed: their sizes
        // now are where a restart continues them.
        files.clear();
        sizes.clear();
        hashes.clear();
        if (in_run)
          for (const auto &w : writers)
            for (const auto &name : w->series_files())
              {
                const std::string path = dir + "/" + name;
                std::error_code   ec;
                const auto        size = std::filesystem::file_size(path, ec);
                if (!ec)
                  {
                    files.push_back(name);
                    sizes.push_back(size);
                    hashes += prefix_hash(path, size) + "\n";
                  }
              }
      }
    std::string list;
    for (const auto &name : files)
      list += name + "\n";
    fdem::transfer(g, loading, "csv files", list);
    fdem::transfer(g, loading, "csv sizes", sizes);
    fdem::transfer(g, loading, "csv hashes", hashes);
    if (loading)
      {
        files.clear();
        std::istringstream in(list);
        for (std::string name; std::getline(in, name);)
          files.push_back(name);
        if (files.size() != sizes.size())
          throw InputError(file + ": bad list of output files");
      }
    for (auto &w : writers)
      w->transfer(g, loading);
  }
} // namespace fdem
