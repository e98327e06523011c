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

} // namespace fdem
