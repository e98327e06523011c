#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_out.h>

#include <fdem/base/errors.h>
#include <fdem/discrete/fragments.h>
#include <fdem/fe/body.h>
#include <fdem/fe/continuum_forces.h>
#include <fdem/io/output_file.h>
#include <fdem/io/snapshot_writer.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace fdem
{
  void
  write_file_atomically(const std::string &path, const std::string &text)
  {
    const std::string tmp = path + ".tmp";
    write_whole_file(tmp, text);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      {
        std::remove(tmp.c_str());
        throw WriteError(path + ": cannot rename the temporary output file");
      }
  }

  void
  write_pvd_atomically(
    const std::string                                 &path,
    const std::vector<std::pair<double, std::string>> &records)
  {
    std::ostringstream pvd;
    dealii::DataOutBase::write_pvd_record(pvd, records);
    write_file_atomically(path, pvd.str());
  }

  namespace
  {
    // The fields of a body's snapshot: displacement (from the reference
    // and from the start of the dynamic run) and velocity per DoF, the
    // stresses, von Mises, body and fragment per cell.
    struct BodyFields
    {
      dealii::Vector<double> u, v, ud;
      dealii::Vector<double> sxx, syy, sxy, szz, mises, body, fragment;
    };

    BodyFields
    body_fields(const NodalState          &s,
                const Body                &b,
                const ContinuumForces     &continuum,
                const std::vector<double> &x_start,
                const std::vector<double> &y_start,
                const Fragments           *fragments)
    {
      using namespace dealii;
      BodyFields f;
      const auto n = b.dof_handler.n_dofs();
      f.u.reinit(n);
      f.v.reinit(n);
      f.ud.reinit(n);
      for (unsigned int k = 0; k < b.n_nodes; ++k)
        {
          const unsigned int g  = b.first_node + k;
          const auto         dx = b.node_dof_x[k], dy = b.node_dof_y[k];
          f.u[dx]  = s.x[g] - s.X[g];
          f.u[dy]  = s.y[g] - s.Y[g];
          f.v[dx]  = s.vx[g];
          f.v[dy]  = s.vy[g];
          f.ud[dx] = s.x[g] - x_start[g];
          f.ud[dy] = s.y[g] - y_start[g];
        }
      const auto         stress = continuum.cell_stress(s, b.index);
      const unsigned int nc     = b.triangulation.n_active_cells();
      for (auto *c :
           {&f.sxx, &f.syy, &f.sxy, &f.szz, &f.mises, &f.body, &f.fragment})
        c->reinit(nc);
      for (unsigned int c = 0; c < nc; ++c)
        {
          const auto &t = stress[c];
          f.sxx[c]      = t[0];
          f.syy[c]      = t[1];
          f.sxy[c]      = t[2];
          f.szz[c]      = t[3];
          f.mises[c]    = std::sqrt(0.5 * ((t[0] - t[1]) * (t[0] - t[1]) +
                                        (t[1] - t[3]) * (t[1] - t[3]) +
                                        (t[3] - t[0]) * (t[3] - t[0])) +
                                 3 * t[2] * t[2]);
          f.body[c]     = b.index;
          f.fragment[c] = fragments ? fragments->cell_fragments(b.index)[c] : 0;
        }
      return f;
    }

    // The body's fields on its mesh, as patches ready to write (the
    // fields must outlive the call only).
    std::unique_ptr<dealii::DataOut<2>>
    body_data_out(const NodalState &s, const Body &b, const BodyFields &f)
    {
      using namespace dealii;
      auto  data_out = std::make_unique<DataOut<2>>();
      auto &out      = *data_out;
      out.attach_dof_handler(b.dof_handler);
      const std::vector<
        DataComponentInterpretation::DataComponentInterpretation>
        vec(2, DataComponentInterpretation::component_is_part_of_vector);
      out.add_data_vector(f.u,
                          std::vector<std::string>(2, "displacement"),
                          DataOut<2>::type_dof_data,
                          vec);
      out.add_data_vector(f.ud,
                          std::vector<std::string>(2, "dynamic_displacement"),
                          DataOut<2>::type_dof_data,
                          vec);
      out.add_data_vector(f.v,
                          std::vector<std::string>(2, "velocity"),
                          DataOut<2>::type_dof_data,
                          vec);
      out.add_data_vector(f.sxx, "stress_xx", DataOut<2>::type_cell_data);
      out.add_data_vector(f.syy, "stress_yy", DataOut<2>::type_cell_data);
      out.add_data_vector(f.sxy, "stress_xy", DataOut<2>::type_cell_data);
      out.add_data_vector(f.szz, "stress_zz", DataOut<2>::type_cell_data);
      out.add_data_vector(f.mises, "von_mises", DataOut<2>::type_cell_data);
      out.add_data_vector(f.body, "body", DataOut<2>::type_cell_data);
      out.add_data_vector(f.fragment, "fragment", DataOut<2>::type_cell_data);
      // Plot on the reference mesh moved by the displacement: ParaView's
      // "Warp By Vector" on 'displacement' shows the current shape.
      out.build_patches(*b.mapping, 1);
      DataOutBase::VtkFlags flags;
      flags.time  = s.time;
      flags.cycle = s.step;
      // deal.II's default, best_compression, spent a third of a small
      // scene's run in zlib (perf: 2,048 triangles, 2,000 steps, 7
      // snapshots); best_speed writes files 10-20 % larger several times
      // faster (doc/performance.md).
      flags.compression_level = DataOutBase::VtkFlags::best_speed;
      out.set_flags(flags);
      return data_out;
    }
  } // namespace

  SnapshotWriter::SnapshotWriter(const std::string &directory)
      : directory(directory)
  {
  }

  void
  SnapshotWriter::restore(
    const std::vector<std::pair<double, std::string>> &old_records)
  {
    records = old_records;
    if (!records.empty())
      write_pvd_atomically(directory + "/solution.pvd", records);
  }

  void
  SnapshotWriter::write(const NodalState                &s,
                        const std::vector<const Body *> &bodies,
                        const ContinuumForces           &continuum,
                        const std::vector<double>       &x_start,
                        const std::vector<double>       &y_start,
                        const Fragments                 *fragments)
  {
    using namespace dealii;
    const unsigned int          index = records.size();
    std::vector<std::string>    pieces;
    std::unique_ptr<DataOut<2>> last;
    char                        tag[32];
    std::snprintf(tag, sizeof(tag), "%05u", index);
    for (const Body *b : bodies)
      {
        const BodyFields fields =
          body_fields(s, *b, continuum, x_start, y_start, fragments);
        auto              data_out = body_data_out(s, *b, fields);
        const std::string name =
          "solution-" + b->parameters.name + "-" + tag + ".vtu";
        std::ostringstream text;
        data_out->write_vtu(text);
        write_file_atomically(directory + "/" + name, text.str());
        pieces.push_back(name);
        last = std::move(data_out);
      }
    // All bodies write the same fields: the last body's DataOut describes
    // them in the PVTU record that joins the pieces.
    {
      std::ostringstream text;
      last->write_pvtu_record(text, pieces);
      const std::string pvtu = std::string("solution-") + tag + ".pvtu";
      write_file_atomically(directory + "/" + pvtu, text.str());
      records.emplace_back(s.time, pvtu);
    }
    write_pvd_atomically(directory + "/solution.pvd", records);
  }
} // namespace fdem
