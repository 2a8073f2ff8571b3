// Who computes which trial (issue 13.4): worker threads on this process and, under `mpirun -n K`, K ranks. Rank 0
// owns the folder; it shares its setup (or its error) and the pending trials (as their partial rows, so a rank
// can complete a row with a missing estimator) with every rank; rank r computes pending[n] for n mod K == r on its
// own threads; at the end every rank's rows (or its error) go to rank 0. Each worker thread owns a TrialWorker
// (its atmosphere model, its in-process SIL loop on its own local bus).
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "campaign/campaign_mpi.hpp"
#include "campaign/trial_table.hpp"

namespace sepnav {

class TrialWorker {
public:
    virtual ~TrialWorker() = default;
    // Completes row (the trial's partial row, or an empty one) for trial.
    virtual void run(std::uint64_t trial, TrialRow& row) = 0;
};

class TrialScheduler {
public:
    explicit TrialScheduler(int jobs);

    bool root() const { return world_.rank == 0; }
    int ranks() const { return world_.size; }
    int rank() const { return world_.rank; }

    // Rank 0's setup error (empty: none) on every rank; throws it everywhere, so no rank waits forever.
    void share_setup(const std::string& error) const;
    // Rank 0's pending trials (with their partial rows) to every rank. Returns this rank's share.
    std::vector<std::uint64_t> share_pending(std::vector<std::uint64_t>& pending,
                                             std::map<std::uint64_t, TrialRow>& rows) const;

    // Runs mine on the worker threads (each with its own worker from make_worker); on_row is called on this thread
    // for each finished row, and every few hundred milliseconds with nothing (for progress). Returns after every
    // worker stopped; the first error of a worker is kept in failure (the others then stop).
    void run(const std::vector<std::uint64_t>& mine, std::map<std::uint64_t, TrialRow>& rows,
             const std::function<std::unique_ptr<TrialWorker>()>& make_worker,
             const std::function<void(const TrialRow*)>& on_row, std::vector<std::uint64_t>& computed,
             std::exception_ptr& failure) const;

    // Every rank's computed rows (or its failure) to rank 0, merged into rows there. Ranks other than 0 rethrow
    // their own failure. At rank 0 failure becomes the first failure of any rank.
    void gather(std::map<std::uint64_t, TrialRow>& rows, const std::vector<std::uint64_t>& computed,
                std::exception_ptr& failure) const;

private:
    int jobs_;
    mpi::World world_;
};

}  // namespace sepnav
