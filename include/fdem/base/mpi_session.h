#ifndef fdem_base_mpi_session_h
#define fdem_base_mpi_session_h

namespace fdem
{
  // MPI is started when something needs it, not at start-up: MPI_Init
  // (with PETSc and Zoltan, which deal.II's MPI_InitFinalize starts with
  // it) costs about 0.4 s and a helper process, which a serial run of a
  // scene without an implicit solve never uses. A process started by an
  // MPI launcher (mpirun, srun with PMIx) starts MPI at once, as every
  // rank must. Call before the first MPI, Trilinos or PETSc object.
  void
  ensure_mpi();

  // Whether MPI has been started (by ensure_mpi or by the launcher rule).
  bool
  mpi_started();
} // namespace fdem

#endif
