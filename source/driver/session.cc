#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <fdem/base/mpi_session.h>
#include <fdem/driver/simulation.h>

#include <cstdlib>
#include <memory>

namespace fdem
{
  namespace
  {
    // The arguments MPI_Init gets (those of the Session, or none) and the
    // deal.II object that finalizes MPI when the Session ends.
    struct MpiState
    {
      int     argc     = 0;
      char   *arg0     = nullptr;
      char  **argv     = &arg0;
      int    *argc_ref = &argc;
      char ***argv_ref = &argv;
      std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
    };

    MpiState &
    mpi_state()
    {
      static MpiState state;
      return state;
    }

    // Launchers set these in every rank they start (Open MPI's mpirun,
    // PMIx and PMI launchers such as srun and MPICH's hydra).
    bool
    started_by_launcher()
    {
      for (const char *v :
           {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
        if (std::getenv(v) != nullptr)
          return true;
      return false;
    }
  } // namespace

  bool
  mpi_started()
  {
    int initialized = 0;
    MPI_Initialized(&initialized);
    return initialized != 0;
  }

  void
  ensure_mpi()
  {
    if (mpi_started())
      return;
    auto &st = mpi_state();
    // A process of its own (not started by a launcher) is an MPI singleton
    // that only ever talks to itself (Trilinos on MPI_COMM_SELF): Open MPI
    // then need not start its run-time daemon nor probe the network
    // transports (UCX), which took 0.3-0.4 s of a start-up of 0.7 s. The
    // user's own settings of these are kept.
    if (!started_by_launcher())
      {
        setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
        setenv("OMPI_MCA_pml", "ob1", 0);
        setenv("OMPI_MCA_btl", "self", 0);
      }
    // MPI_InitFinalize sets the thread limit from its own argument; the
    // limit the Session set stays.
    const unsigned int threads = dealii::MultithreadInfo::n_threads();
    st.mpi =
      std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(*st.argc_ref,
                                                                 *st.argv_ref,
                                                                 1);
    dealii::MultithreadInfo::set_thread_limit(threads);
  }

  struct Session::Impl
  {
  };

  Session::Session(int &argc, char **&argv, const unsigned int threads)
      : impl(std::make_unique<Impl>())
  {
    auto &st    = mpi_state();
    st.argc_ref = &argc;
    st.argv_ref = &argv;
    dealii::MultithreadInfo::set_thread_limit(threads);
    if (started_by_launcher())
      ensure_mpi();
  }

  Session::~Session()
  {
    // MPI (if started) ends with the Session, before the static objects.
    mpi_state().mpi.reset();
  }
} // namespace fdem
