#ifndef fdem_fe_body_h
#define fdem_fe_body_h

#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <fdem/scene/mesh_reader.h>
#include <fdem/scene/parameters.h>

#include <memory>
#include <vector>

namespace fdem
{
  // One deformable body: a mesh region with its own deal.II triangulation,
  // finite element and DoF numbering. Elastic bodies share nodes between
  // cells (FE_SimplexP or FE_Q, vector-valued); fracturable bodies give every
  // triangle its own nodes (FE_SimplexDGP). Bodies are topologically separate:
  // a point of the scene mesh shared by two bodies becomes one vertex in each.
  //
  // The body also numbers its nodes (a node is a support point, carrying an
  // x and a y DoF) into the scene's flat nodal arrays, from first_node on.
  class Body
  {
  public:
    Body(const BodyParameters    &parameters,
         const SceneMesh         &mesh,
         const SceneMesh::Region &region,
         unsigned int             index,
         unsigned int             first_node,
         const std::string       &mesh_file);

    const BodyParameters &parameters;
    const unsigned int    index;
    bool                  simplex; // triangles (else quadrilaterals)
    // Kind::fracturable: element-wise (DG) nodes, the interior edges
    // cohesive interfaces that can break.
    bool fracturable;

    dealii::Triangulation<2>                  triangulation;
    std::unique_ptr<dealii::FiniteElement<2>> fe;
    std::unique_ptr<dealii::Mapping<2>>       mapping;
    std::unique_ptr<dealii::Quadrature<2>>    quadrature;
    dealii::DoFHandler<2>                     dof_handler;

    unsigned int first_node;
    unsigned int n_nodes;
    // Per body-local node: its two DoFs and the triangulation vertex it
    // sits on.
    std::vector<dealii::types::global_dof_index> node_dof_x, node_dof_y;
    std::vector<unsigned int>                    node_vertex;
    // Per active cell: body-local nodes in the order of the cell's vertices.
    std::vector<std::vector<unsigned int>> cell_nodes;
    // Per active cell: the Gmsh element tag it came from.
    std::vector<std::size_t> cell_element_tag;
    // Per triangulation vertex: the scene mesh point it came from.
    std::vector<unsigned int> vertex_point;
    // Per scene mesh point used by this body: its vertex (or invalid).
    std::vector<unsigned int> point_vertex;
  };
} // namespace fdem

#endif
