// A small driver of the Slurm backend (core/app/slurm_backend.hpp) for
// slurm_backend_integration.sh: submits `ARGV... --shard K/N` as an N-task array with
// submit_array, follows it with wait_for_array and prints one line per task.
//
//   slurm_backend_probe --slurm-dir DIR --work-dir DIR --shards N [--partition P] [--time T]
//                       [--mem M] [--cpus N] [--extra OPT]... [--poll-ms MS] [--timeout-s S]
//                       -- ARGV...
//
// Exit status: 0 every task succeeded, 1 some task failed or the wait timed out, 2 a usage
// error or a SlurmError (its message on stderr).
#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/slurm_backend.hpp"

namespace slurm = vertisim::app::slurm;

int main(int argc, char** argv) {
  slurm::SlurmArray job;
  job.job_name = "vertisim-probe";
  slurm::WaitOptions wait;
  wait.poll_interval = std::chrono::milliseconds(500);
  wait.timeout = std::chrono::seconds(120);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::size_t i = 0;
  auto value = [&](const std::string& flag) -> std::string {
    if (i + 1 >= args.size()) {
      std::cerr << "slurm_backend_probe: " << flag << " needs a value\n";
      std::exit(2);
    }
    return args[++i];
  };
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {
      job.task_argv.assign(args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
      break;
    }
    if (a == "--slurm-dir") {
      job.slurm_dir = value(a);
    } else if (a == "--work-dir") {
      job.working_dir = value(a);
    } else if (a == "--shards") {
      job.shards = std::stoi(value(a));
    } else if (a == "--partition") {
      job.resources.partition = value(a);
    } else if (a == "--time") {
      job.resources.time = value(a);
    } else if (a == "--mem") {
      job.resources.mem = value(a);
    } else if (a == "--cpus") {
      job.resources.cpus_per_task = std::stoi(value(a));
    } else if (a == "--extra") {
      job.resources.extra.push_back(value(a));
    } else if (a == "--poll-ms") {
      wait.poll_interval = std::chrono::milliseconds(std::stoi(value(a)));
    } else if (a == "--timeout-s") {
      wait.timeout = std::chrono::seconds(std::stoi(value(a)));
    } else {
      std::cerr << "slurm_backend_probe: unknown option " << a << "\n";
      return 2;
    }
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const slurm::SubmittedArray sub = slurm::submit_array(job);
    std::cout << "submitted job " << sub.job_id << " (" << job.shards << " tasks), script "
              << sub.script << std::endl;
    wait.progress = [](const slurm::ArrayProgress& p) {
      std::cout << "progress: job " << p.job_id << ": " << p.pending << " pending, " << p.running
                << " running, " << p.finished << "/" << p.shards << " done";
      if (!p.pending_reason.empty()) std::cout << " (" << p.pending_reason << ")";
      std::cout << " at " << p.elapsed_s << " s" << std::endl;
    };
    const slurm::ArrayOutcome out =
        slurm::wait_for_array(sub.job_id, job.shards, job.slurm_dir, wait);
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const slurm::TaskOutcome& t : out.tasks) std::cout << slurm::describe(t) << "\n";
    std::cout << "submit to end: " << total << " s" << (out.timed_out ? " (timed out)" : "")
              << std::endl;
    return out.all_succeeded() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
