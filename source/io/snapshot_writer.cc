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
        const auto     n = b->dof_handler.n_dofs();
        Vector<double> u(n), v(n), ud(n);
        for (unsigned int k = 0; k < b->n_nodes; ++k)
          {
            const unsigned int g  = b->first_node + k;
            const auto         dx = b->node_dof_x[k], dy = b->node_dof_y[k];
            u[dx]  = s.x[g] - s.X[g];
            u[dy]  = s.y[g] - s.Y[g];
            v[dx]  = s.vx[g];
            v[dy]  = s.vy[g];
            ud[dx] = s.x[g] - x_start[g];
            ud[dy] = s.y[g] - y_start[g];
          }
        const auto         stress = continuum.cell_stress(s, b->index);
        const unsigned int nc     = b->triangulation.n_active_cells();
        Vector<double> sxx(nc), syy(nc), sxy(nc), szz(nc), mises(nc), body(nc),
          fragment(nc);
        for (unsigned int c = 0; c < nc; ++c)
          {
            const auto &t = stress[c];
            sxx[c]        = t[0];
            syy[c]        = t[1];
            sxy[c]        = t[2];
            szz[c]        = t[3];
            mises[c]      = std::sqrt(0.5 * ((t[0] - t[1]) * (t[0] - t[1]) +
                                        (t[1] - t[3]) * (t[1] - t[3]) +
                                        (t[3] - t[0]) * (t[3] - t[0])) +
                                 3 * t[2] * t[2]);
            body[c]       = b->index;
            fragment[c] =
              fragments ? fragments->cell_fragments(b->index)[c] : 0;
          }
        auto  data_out = std::make_unique<DataOut<2>>();
        auto &out      = *data_out;
        out.attach_dof_handler(b->dof_handler);
        const std::vector<
          DataComponentInterpretation::DataComponentInterpretation>
          vec(2, DataComponentInterpretation::component_is_part_of_vector);
        out.add_data_vector(u,
                            std::vector<std::string>(2, "displacement"),
                            DataOut<2>::type_dof_data,
                            vec);
        out.add_data_vector(ud,
                            std::vector<std::string>(2, "dynamic_displacement"),
                            DataOut<2>::type_dof_data,
                            vec);
        out.add_data_vector(v,
                            std::vector<std::string>(2, "velocity"),
                            DataOut<2>::type_dof_data,
                            vec);
        out.add_data_vector(sxx, "stress_xx", DataOut<2>::type_cell_data);
        out.add_data_vector(syy, "stress_yy", DataOut<2>::type_cell_data);
        out.add_data_vector(sxy, "stress_xy", DataOut<2>::type_cell_data);
        out.add_data_vector(szz, "stress_zz", DataOut<2>::type_cell_data);
        out.add_data_vector(mises, "von_mises", DataOut<2>::type_cell_data);
        out.add_data_vector(body, "body", DataOut<2>::type_cell_data);
        out.add_data_vector(fragment, "fragment", DataOut<2>::type_cell_data);
        // Plot on the reference mesh moved by the displacement: ParaView's
        // "Warp By Vector" on 'displacement' shows the current shape.
        out.build_patches(*b->mapping, 1);
        DataOutBase::VtkFlags flags;
        flags.time  = s.time;
        flags.cycle = s.step;
        out.set_flags(flags);
        const std::string name =
          "solution-" + b->parameters.name + "-" + tag + ".vtu";
        std::ostringstream text;
        out.write_vtu(text);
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
