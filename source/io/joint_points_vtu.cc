#include <fdem/io/joint_points_vtu.h>

#include <cmath>
#include <sstream>

namespace fdem
{
  std::string
  joint_points_vtu(const PotentialContactForce &contact, const NodalState &s)
  {
    using JointPoint                 = PotentialContactForce::JointPoint;
    const auto        &joint_points_ = contact.joint_points();
    const unsigned int n             = joint_points_.size();
    std::ostringstream out;
    out.precision(9);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
           "version=\"0.1\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
        << n << "\" NumberOfCells=\"" << n << "\">\n<Points>\n"
        << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (const auto &jp : joint_points_)
      out << 0.5 * (s.x[jp.a] + s.x[jp.b]) << " "
          << 0.5 * (s.y[jp.a] + s.y[jp.b]) << " 0\n";
    out << "</DataArray>\n</Points>\n<Cells>\n"
        << "<DataArray type=\"Int32\" Name=\"connectivity\" "
           "format=\"ascii\">\n";
    for (unsigned int i = 0; i < n; ++i)
      out << i << "\n";
    out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" "
           "format=\"ascii\">\n";
    for (unsigned int i = 0; i < n; ++i)
      out << i + 1 << "\n";
    out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
           "format=\"ascii\">\n";
    for (unsigned int i = 0; i < n; ++i)
      out << "1\n";
    out << "</DataArray>\n</Cells>\n<PointData>\n";
    auto field = [&](const std::string &name, auto value) {
      out << "<DataArray type=\"Float64\" Name=\"" << name
          << "\" format=\"ascii\">\n";
      for (const auto &jp : joint_points_)
        out << value(jp) << "\n";
      out << "</DataArray>\n";
    };
    field("joint", [](const JointPoint &jp) { return double(jp.joint); });
    field("shear_displacement",
          [&](const JointPoint &jp) { return contact.joint_displacement(jp); });
    field("shear_stress", [](const JointPoint &jp) {
      return jp.in_contact ? std::abs(jp.shear) / jp.length : 0.;
    });
    field("normal_stress", [](const JointPoint &jp) {
      return jp.in_contact ? jp.normal / jp.length : 0.;
    });
    field("in_contact",
          [](const JointPoint &jp) { return jp.in_contact ? 1. : 0.; });
    out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    return out.str();
  }
} // namespace fdem
