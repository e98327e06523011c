#include <deal.II/base/data_out_base.h>

#include <fdem/base/errors.h>
#include <fdem/discrete/cohesive_interfaces.h>
#include <fdem/io/crack_writer.h>
#include <fdem/io/snapshot_writer.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace fdem
{
  CrackWriter::CrackWriter(const std::string &directory)
      : directory(directory)
  {
  }

  void
  CrackWriter::write(const NodalState &s, const CohesiveInterfaces &interfaces)
  {
    const auto        &broken = interfaces.broken_interfaces();
    const unsigned int n      = broken.size();
    std::ostringstream t;
    t.precision(9);
    t << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n"
      << "      <DataArray type=\"Float64\" Name=\"TIME\" "
         "NumberOfTuples=\"1\" format=\"ascii\">"
      << s.time << "</DataArray>\n"
      << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << 2 * n << "\" NumberOfCells=\"" << n
      << "\">\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
    for (const unsigned int i : broken)
      {
        const unsigned int *nd = interfaces.nodes(i);
        for (unsigned int e = 0; e < 2; ++e)
          t << 0.5 * (s.x[nd[e]] + s.x[nd[2 + e]]) << " "
            << 0.5 * (s.y[nd[e]] + s.y[nd[2 + e]]) << " 0\n";
      }
    t << "        </DataArray>\n      </Points>\n      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" "
         "format=\"ascii\">\n";
    for (unsigned int k = 0; k < n; ++k)
      t << 2 * k << " " << 2 * k + 1 << "\n";
    t << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
    for (unsigned int k = 0; k < n; ++k)
      t << 2 * (k + 1) << "\n";
    t << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (unsigned int k = 0; k < n; ++k)
      t << "3\n"; // VTK_LINE
    t << "        </DataArray>\n      </Cells>\n"
      << "      <CellData Scalars=\"mode\">\n";
    const auto array = [&](const char *type, const char *name, auto value) {
      t << "        <DataArray type=\"" << type << "\" Name=\"" << name
        << "\" format=\"ascii\">\n";
      for (const unsigned int i : broken)
        t << value(i) << "\n";
      t << "        </DataArray>\n";
    };
    array("Int32", "mode", [&](unsigned int i) {
      return static_cast<int>(interfaces.crack(i).mode);
    });
    array("Float64", "mode_I_fraction", [&](unsigned int i) {
      return interfaces.crack(i).mode_I_fraction;
    });
    array("Float64", "time_of_breaking", [&](unsigned int i) {
      return interfaces.crack(i).time;
    });
    array("Float64", "energy", [&](unsigned int i) {
      return interfaces.crack(i).energy;
    });
    array("Float64", "length", [&](unsigned int i) {
      return interfaces.crack(i).length;
    });
    array("Int32", "body", [&](unsigned int i) {
      return interfaces.location(i).body;
    });
    array("Int32", "interface", [&](unsigned int i) { return i; });
    t << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n"
      << "</VTKFile>\n";

    char tag[32];
    std::snprintf(tag, sizeof(tag), "%05u", unsigned(records.size()));
    const std::string name = std::string("cracks-") + tag + ".vtu";
    write_file_atomically(directory + "/" + name, t.str());
    records.emplace_back(s.time, name);
    write_pvd_atomically(directory + "/cracks.pvd", records);
  }

  void
  CrackWriter::restore(
    const std::vector<std::pair<double, std::string>> &old_records)
  {
    records = old_records;
    if (!records.empty())
      write_pvd_atomically(directory + "/cracks.pvd", records);
  }

  FragmentLog::FragmentLog(const std::string &file, const bool append)
      : out(file, append)
  {
    if (!append)
      out.write("time,step,fragments,largest_mass,median_mass,smallest_mass,"
                "n_above_50pct,n_10_to_50pct,n_1_to_10pct,n_below_1pct\n");
  }

  void
  FragmentLog::write(const double                            time,
                     const unsigned long                     step,
                     const std::vector<Fragments::Fragment> &fragments,
                     const std::vector<double>              &body_mass)
  {
    std::vector<double> m;
    unsigned int        classes[4] = {0, 0, 0, 0};
    for (const auto &f : fragments)
      {
        m.push_back(f.mass);
        const double share = f.mass / body_mass[f.body];
        ++classes[share > 0.5 ? 0 : share > 0.1 ? 1 : share > 0.01 ? 2 : 3];
      }
    std::sort(m.begin(), m.end());
    const double largest  = m.empty() ? 0 : m.back();
    const double smallest = m.empty() ? 0 : m.front();
    const double median =
      m.empty() ?
        0 :
        (m.size() % 2 ? m[m.size() / 2] :
                        0.5 * (m[m.size() / 2 - 1] + m[m.size() / 2]));
    char buf[256];
    std::snprintf(buf,
                  sizeof(buf),
                  "%.9g,%lu,%zu,%.9g,%.9g,%.9g,%u,%u,%u,%u\n",
                  time,
                  step,
                  fragments.size(),
                  largest,
                  median,
                  smallest,
                  classes[0],
                  classes[1],
                  classes[2],
                  classes[3]);
    out.write(buf);
  }

  TrajectoryLog::TrajectoryLog(const std::string &file, const bool append)
      : out(file, append)
  {
    if (!append)
      out.write("time,fragment,mass,cx,cy,vx,vy,omega,kinetic,parent\n");
  }

  void
  TrajectoryLog::write(const double                            time,
                       const std::vector<Fragments::Fragment> &fragments,
                       const std::vector<bool>                &body_fracturable)
  {
    std::string rows;
    char        buf[256];
    for (unsigned int k = 0; k < fragments.size(); ++k)
      {
        const auto &f = fragments[k];
        if (!body_fracturable[f.body])
          continue;
        std::snprintf(buf,
                      sizeof(buf),
                      "%.6f,%u,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%u\n",
                      time,
                      k,
                      f.mass,
                      f.x,
                      f.y,
                      f.vx,
                      f.vy,
                      f.omega,
                      f.kinetic,
                      f.parent);
        rows += buf;
      }
    if (!rows.empty())
      out.write(rows);
  }

  WallLog::WallLog(const std::string              &file,
                   const std::vector<std::string> &walls,
                   const bool                      append)
      : out(file, append)
  {
    if (append)
      return;
    std::string header = "time";
    for (const auto &w : walls)
      for (const char *c :
           {"_fx", "_fy", "_impulse_x", "_impulse_y", "_energy"})
        header += "," + w + c;
    out.write(header + "\n");
  }

  void
  WallLog::write(const double                              time,
                 const std::vector<std::array<double, 5>> &loads)
  {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.9g", time);
    std::string row = buf;
    for (const auto &l : loads)
      for (const double v : l)
        {
          std::snprintf(buf, sizeof(buf), ",%.9g", v);
          row += buf;
        }
    out.write(row + "\n");
  }
} // namespace fdem
