// `fdem --study`: the members of a study handed out to the MPI ranks.
#include <fdem/base/checkpoint.h>
#include <fdem/study/study.h>

#include <mpi.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

namespace fdem::study
{
  namespace
  {
    // Waits at a barrier without spinning: a rank that has run out of
    // members must not take a core from the ranks still running theirs.
    void
    quiet_barrier(MPI_Comm comm)
    {
      MPI_Request request;
      MPI_Ibarrier(comm, &request);
      int done = 0;
      while (!done)
        {
          MPI_Test(&request, &done, MPI_STATUS_IGNORE);
          if (!done)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }

    // Every rank reads the study (the same file gives the same members);
    // bad input stops every rank before any run, reported once. Null on
    // bad input.
    std::unique_ptr<Study>
    read_study(const std::string &file, const int rank, const int initialized)
    {
      std::unique_ptr<Study> study;
      std::string            error;
      try
        {
          study = std::make_unique<Study>(file);
          if (rank == 0)
            study->write_inputs();
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
      int bad = !error.empty();
      if (initialized)
        MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
      if (bad)
        {
          if (rank == 0)
            std::cerr << "fdem: error: "
                      << (error.empty() ? "another rank failed to read the "
                                          "study" :
                                          error)
                      << "\n";
          return nullptr;
        }
      return study;
    }

    // The pending members, as rank 0 sees them before anyone runs.
    std::vector<int>
    pending_members(const Study &study, const int rank, const int initialized)
    {
      std::vector<int> pending;
      if (rank == 0)
        for (const auto &m : study.members())
          if (!study.finished(m))
            pending.push_back(m.index);
      int n_pending = pending.size();
      if (initialized)
        {
          MPI_Bcast(&n_pending, 1, MPI_INT, 0, MPI_COMM_WORLD);
          pending.resize(n_pending);
          MPI_Bcast(pending.data(), n_pending, MPI_INT, 0, MPI_COMM_WORLD);
        }
      return pending;
    }

    void
    announce(std::ostream &out,
             const Study  &study,
             const int     size,
             const int     n_pending)
    {
      const auto &members = study.members();
      out << "fdem: study '" << study.parameters().name
          << "': " << members.size() << " members ("
          << members.size() - n_pending << " finished before, skipped), "
          << size << " rank" << (size > 1 ? "s" : "") << "; output in "
          << study.directory() << "/\n";
      if (size > n_pending)
        out << "fdem: study: " << size << " ranks for " << n_pending
            << " pending members: " << size - n_pending
            << " rank(s) have nothing to do\n";
      out << std::flush;
    }

    // A shared counter on rank 0: each rank takes the next pending member
    // when it is free (MPI one-sided atomics, so rank 0 runs members too).
    // Without MPI a plain count.
    class MemberCounter
    {
    public:
      MemberCounter(const int rank, const int initialized)
          : initialized(initialized)
      {
        if (initialized)
          {
            MPI_Win_allocate(rank == 0 ? sizeof(long) : 0,
                             sizeof(long),
                             MPI_INFO_NULL,
                             MPI_COMM_WORLD,
                             &counter,
                             &win);
            if (rank == 0)
              {
                MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win);
                *counter = 0;
                MPI_Win_unlock(0, win);
              }
            MPI_Barrier(MPI_COMM_WORLD);
          }
      }

      long
      next()
      {
        long i = serial++;
        if (initialized)
          {
            const long one = 1;
            MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win);
            MPI_Fetch_and_op(&one, &i, MPI_LONG, 0, 0, MPI_SUM, win);
            MPI_Win_unlock(0, win);
          }
        return i;
      }

      // After every rank has taken its last member.
      void
      free()
      {
        MPI_Win_free(&win);
      }

    private:
      const int initialized;
      MPI_Win   win     = MPI_WIN_NULL;
      long     *counter = nullptr;
      long      serial  = 0;
    };

    // Runs the pending members this rank takes; 1 if a signal stopped one.
    int
    run_members(const Study            &study,
                const std::vector<int> &pending,
                MemberCounter          &counter,
                const std::string      &who,
                std::ostream           &out)
    {
      const auto &members   = study.members();
      const long  n_pending = pending.size();
      for (long i = counter.next(); i < n_pending; i = counter.next())
        {
          const auto &m = members[pending[i]];
          out << who << "member " << m.name << " (" << i + 1 << " of "
              << n_pending << ") started\n"
              << std::flush;
          bool       stop = false;
          const auto r    = study.run_member(m, stop);
          if (stop)
            {
              out << who << "member " << m.name
                  << " stopped by a signal; the study resumes it when "
                     "rerun (from its checkpoint if it had reached its run)\n"
                  << std::flush;
              return 1;
            }
          out << who << "member " << m.name << " " << r.status << " in "
              << r.wall_seconds << " s"
              << (r.status == "ok" ?
                    (r.failed ? ", slope failed" : ", slope stable") :
                    ": " + r.message)
              << "\n"
              << std::flush;
        }
      return 0;
    }

    // Rank 0 at the end: the table and a count of the members by status.
    void
    summarize(const Study &study, std::ostream &out)
    {
      const unsigned int missing = study.write_table();
      unsigned int       n_ok = 0, n_failed = 0, n_bad = 0;
      for (const auto &m : study.members())
        if (study.finished(m))
          {
            // The status is the member's result row; read it back.
            std::ifstream in(study.member_directory(m) + "/result.csv");
            std::string   h, row;
            std::getline(in, h);
            std::getline(in, row);
            if (row.find(",ok,") != std::string::npos)
              ++n_ok;
            else if (row.find(",failed,") != std::string::npos)
              ++n_failed;
            else
              ++n_bad;
          }
      out << "fdem: study: " << n_ok << " members ran to the end, " << n_failed
          << " stopped by a blow-up check, " << n_bad << " could not run, "
          << missing << " pending; table in " << study.directory()
          << "/study.csv\n";
    }
  } // namespace

  int
  run_study(const std::string &file, std::ostream &out)
  {
    int initialized = 0;
    MPI_Initialized(&initialized);
    int rank = 0, size = 1;
    if (initialized)
      {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
      }
    const std::string who =
      size > 1 ? "fdem: study [rank " + std::to_string(rank) + "]: " :
                 "fdem: study: ";

    const auto study = read_study(file, rank, initialized);
    if (!study)
      return 1;
    const auto pending = pending_members(*study, rank, initialized);
    if (rank == 0)
      announce(out, *study, size, pending.size());
    if (Parameters::from_file(
          study->parameters().resolve(study->parameters().base_scene))
          .checkpoint.on_signal)
      install_stop_handlers();

    MemberCounter counter(rank, initialized);
    int           stopped = run_members(*study, pending, counter, who, out);
    if (initialized)
      {
        quiet_barrier(MPI_COMM_WORLD);
        counter.free();
        MPI_Allreduce(
          MPI_IN_PLACE, &stopped, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
      }
    if (rank == 0)
      summarize(*study, out);
    return stopped ? 4 : 0;
  }
} // namespace fdem::study
