// How many processors this process may run on.
#pragma once

namespace csmp {

/// The processors the process may run on: its CPU affinity mask (what `taskset`, a
/// cgroup's cpuset or a batch scheduler such as Slurm allots), else the machine's
/// count; at least 1.
int UsableCpus();

}  // namespace csmp
