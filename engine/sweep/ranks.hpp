#pragma once
// The processes a sweep runs on (calibration.md: "the same command under MPI hands runs to
// ranks; rank 0 writes the table"). One process, or, in a build with MPI (OpenMPI from
// Debian) started by mpirun, the ranks of the MPI job. Every rank runs whole runs as
// children of its own; only the table travels through MPI.
#include <string>
#include <vector>

namespace ecc::sweep {

class Ranks {
public:
    // Joins the MPI job if this process was started by mpirun (and the build has MPI).
    Ranks();
    ~Ranks();
    Ranks(const Ranks&) = delete;
    Ranks& operator=(const Ranks&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    // This machine's cores, shared among the ranks on it.
    int cores() const;

    // Rank 0 gets every rank's text in rank order; the others get none.
    std::vector<std::string> gather(const std::string& text) const;
    // Whether any rank's flag is true (every rank gets the answer).
    bool any(bool flag) const;

private:
    int rank_ = 0;
    int size_ = 1;
    int ranks_on_this_machine_ = 1;
    bool joined_ = false;
};

} // namespace ecc::sweep
