// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim batch: the scheduler. Serial without MPI; under mpirun, rank 0 hands out one task at a
// time to whichever rank asks (dynamic scheduling) and works on tasks itself between requests,
// serving the others from its filters' progress events.
#include "selfsimBatch.h"

#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#ifdef SELFSIM_HAVE_MPI
#include <vtkMPICommunicator.h>
#include <vtkMPIController.h>
#include <vtkMultiProcessStream.h>
#include <vtkNew.h>
#endif

namespace selfsim
{
namespace batch
{
namespace
{
// Whether this process was started by an MPI launcher (mpirun, srun): MPI is initialised only
// then, so that a plain `selfsim batch` needs no MPI runtime.
bool LaunchedByMpi()
{
  for (const char* variable :
    { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS" })
  {
    if (std::getenv(variable))
    {
      return true;
    }
  }
  return false;
}

#ifdef SELFSIM_HAVE_MPI
constexpr int RequestTag = 72101;
constexpr int AssignTag = 72102;
#endif
} // namespace

struct Scheduler::Implementation
{
#ifdef SELFSIM_HAVE_MPI
  vtkMPIController* Controller = nullptr;
  vtkMPICommunicator* Communicator = nullptr;
#endif
  // Rank 0 during Run: serves pending requests (non-blocking) or waits for one.
  std::function<bool(bool)> Serve;
};

Scheduler::Scheduler(int* argc, char*** argv)
  : Internal(new Implementation)
{
#ifdef SELFSIM_HAVE_MPI
  if (LaunchedByMpi())
  {
    this->Internal->Controller = vtkMPIController::New();
    this->Internal->Controller->Initialize(argc, argv);
    vtkMultiProcessController::SetGlobalController(this->Internal->Controller);
    this->Internal->Communicator =
      vtkMPICommunicator::SafeDownCast(this->Internal->Controller->GetCommunicator());
    this->RankId = this->Internal->Controller->GetLocalProcessId();
    this->Ranks = this->Internal->Controller->GetNumberOfProcesses();
  }
#else
  (void)argc;
  (void)argv;
#endif
  // Ranks on one machine share its cores: unless told otherwise, each takes its share (the
  // results do not depend on the thread count).
  if (this->Ranks > 1 && !std::getenv("OMP_NUM_THREADS"))
  {
    // The ranks on this machine, as the launcher says (Open MPI, MPICH), else all of them.
    int local = this->Ranks;
    for (const char* variable : { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS" })
    {
      if (const char* value = std::getenv(variable))
      {
        local = std::max(1, std::atoi(value));
        break;
      }
    }
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    omp_set_num_threads(static_cast<int>(std::max(1u, cores / static_cast<unsigned>(local))));
  }
}

Scheduler::~Scheduler()
{
#ifdef SELFSIM_HAVE_MPI
  if (this->Internal->Controller)
  {
    this->Internal->Controller->Finalize();
    vtkMultiProcessController::SetGlobalController(nullptr);
    this->Internal->Controller->Delete();
  }
#endif
  delete this->Internal;
}

void Scheduler::Poll()
{
  if (this->Internal->Serve)
  {
    this->Internal->Serve(false);
  }
}

std::string Scheduler::Broadcast(const std::string& text)
{
#ifdef SELFSIM_HAVE_MPI
  if (this->Internal->Controller && this->Ranks > 1)
  {
    vtkMultiProcessStream stream;
    if (this->RankId == 0)
    {
      stream << text;
    }
    this->Internal->Controller->Broadcast(stream, 0);
    std::string received;
    stream >> received;
    return received;
  }
#endif
  return text;
}

void Scheduler::Barrier()
{
#ifdef SELFSIM_HAVE_MPI
  if (this->Internal->Controller && this->Ranks > 1)
  {
    this->Internal->Controller->Barrier();
  }
#endif
}

std::vector<nlohmann::json> Scheduler::Run(size_t n,
  const std::function<nlohmann::json(size_t)>& run,
  const std::function<void(size_t, const nlohmann::json&)>& done)
{
  std::vector<nlohmann::json> results(n);
  if (this->Ranks == 1)
  {
    for (size_t i = 0; i < n; ++i)
    {
      results[i] = run(i);
      done(i, results[i]);
    }
    return results;
  }
#ifdef SELFSIM_HAVE_MPI
  vtkMPICommunicator* communicator = this->Internal->Communicator;
  if (this->RankId == 0)
  {
    size_t next = 0;
    int finished = 0;
    // Answers one request: records the result it carries and hands out the next task (or -1).
    this->Internal->Serve = [&](bool wait) -> bool
    {
      bool served = false;
      for (;;)
      {
        int flag = 0;
        int source = 0;
        communicator->Iprobe(vtkMultiProcessController::ANY_SOURCE, RequestTag, &flag, &source);
        if (!flag)
        {
          if (wait && !served)
          {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
          }
          return served;
        }
        vtkMultiProcessStream request;
        this->Internal->Controller->Receive(request, source, RequestTag);
        int hasResult = 0;
        int index = 0;
        std::string text;
        request >> hasResult >> index >> text;
        if (hasResult && index >= 0 && static_cast<size_t>(index) < n)
        {
          // Whatever the result holds, the rank gets its next task: a result that does not
          // parse or report is the task's failure, never a stalled rank.
          nlohmann::json& result = results[static_cast<size_t>(index)];
          try
          {
            result = nlohmann::json::parse(text);
          }
          catch (const std::exception& error)
          {
            result = nlohmann::json{ { "transfer_error",
              std::string("the result of rank ") + std::to_string(source) + " for task " +
                std::to_string(index) + " did not arrive intact: " + error.what() } };
          }
          try
          {
            done(static_cast<size_t>(index), result);
          }
          catch (const std::exception&)
          {
            // done only reports; the result stays for the caller.
          }
        }
        int assign = -1;
        if (next < n)
        {
          assign = static_cast<int>(next++);
        }
        else
        {
          ++finished;
        }
        this->Internal->Controller->Send(&assign, 1, source, AssignTag);
        served = true;
      }
    };
    while (next < n)
    {
      this->Internal->Serve(false); // first the ranks that are waiting
      if (next >= n)
      {
        break;
      }
      const size_t mine = next++;
      results[mine] = run(mine);
      done(mine, results[mine]);
      this->Internal->Serve(false);
    }
    while (finished < this->Ranks - 1)
    {
      this->Internal->Serve(true);
    }
    this->Internal->Serve = nullptr;
    return results;
  }
  int hasResult = 0;
  int index = 0;
  std::string text;
  for (;;)
  {
    vtkMultiProcessStream request;
    request << hasResult << index << text;
    this->Internal->Controller->Send(request, 0, RequestTag);
    int assign = -1;
    this->Internal->Controller->Receive(&assign, 1, 0, AssignTag);
    if (assign < 0)
    {
      break;
    }
    index = assign;
    text = run(static_cast<size_t>(assign))
             .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    hasResult = 1;
  }
  return {};
#else
  return results;
#endif
}
} // namespace batch
} // namespace selfsim
