#include "sweep/ranks.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#ifdef ECC_WITH_MPI
#include <mpi.h>
#endif

namespace ecc::sweep {

#ifdef ECC_WITH_MPI
namespace {

// mpirun (OpenMPI) tells each process it starts how many ranks share its machine.
int local_ranks() {
    const char* value = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    return value != nullptr ? std::max(1, std::atoi(value)) : 1;
}

} // namespace
#endif

Ranks::Ranks() {
#ifdef ECC_WITH_MPI
    if (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr) {
        MPI_Init(nullptr, nullptr);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
        ranks_on_this_machine_ = local_ranks();
        joined_ = true;
    }
#endif
}

Ranks::~Ranks() {
#ifdef ECC_WITH_MPI
    if (joined_) {
        MPI_Finalize();
    }
#endif
}

int Ranks::cores() const {
    const int machine = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, machine / ranks_on_this_machine_);
}

std::vector<std::string> Ranks::gather(const std::string& text) const {
    if (!joined_) {
        return {text};
    }
#ifdef ECC_WITH_MPI
    int length = static_cast<int>(text.size());
    std::vector<int> lengths(rank_ == 0 ? size_ : 0);
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> offsets(lengths.size(), 0);
    for (std::size_t r = 1; r < lengths.size(); ++r) {
        offsets[r] = offsets[r - 1] + lengths[r - 1];
    }
    std::string all(rank_ == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0,
                    '\0');
    MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
                0, MPI_COMM_WORLD);
    std::vector<std::string> texts;
    for (std::size_t r = 0; r < lengths.size(); ++r) {
        texts.push_back(
            all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
    }
    return texts;
#else
    return {text};
#endif
}

bool Ranks::any(bool flag) const {
    if (!joined_) {
        return flag;
    }
#ifdef ECC_WITH_MPI
    int mine = flag ? 1 : 0, result = 0;
    MPI_Allreduce(&mine, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return result != 0;
#else
    return flag;
#endif
}

} // namespace ecc::sweep
