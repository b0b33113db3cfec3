// Throwaway: BoomerAMG-PCG against Jacobi-PCG on a dumped pressure matrix (serial).
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>
using clk = std::chrono::steady_clock;
static double secs(clk::time_point a) { return std::chrono::duration<double>(clk::now() - a).count(); }
int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    std::FILE* in = std::fopen(argv[1], "rb");
    std::uint64_t n, m;
    std::fread(&n, 8, 1, in); std::fread(&m, 8, 1, in);
    std::vector<std::uint64_t> start(n + 1); std::fread(start.data(), 8, n + 1, in);
    std::vector<std::uint32_t> col(m); std::fread(col.data(), 4, m, in);
    std::vector<double> c(m), diag(n), rhs(n), x0(n); double rel;
    std::fread(c.data(), 8, m, in); std::fread(diag.data(), 8, n, in); std::fread(rhs.data(), 8, n, in);
    std::fread(x0.data(), 8, n, in); std::fread(&rel, 8, 1, in);
    std::printf("n %lu entries %lu (%.1f a row) relative tol %.3g\n", n, m, double(m) / n, rel);
    // CSR of A = diag - C, without zero couplings.
    std::vector<HYPRE_Int> ncols(n), cols; std::vector<double> vals; std::vector<HYPRE_BigInt> rows(n);
    for (std::uint64_t a = 0; a < n; ++a) {
        rows[a] = a; int k = 1; cols.push_back(a); vals.push_back(diag[a]);
        for (auto e = start[a]; e < start[a + 1]; ++e) if (col[e] != a && c[e] != 0) { cols.push_back(col[e]); vals.push_back(-c[e]); ++k; }
        ncols[a] = k;
    }
    std::printf("nnz %zu\n", vals.size());
    // Jacobi-PCG serial from x0.
    {
        auto t = clk::now();
        std::vector<double> x = x0, r(n), z(n), p(n), q(n);
        auto matvec = [&](const std::vector<double>& v, std::vector<double>& out) {
            std::size_t off = 0;
            for (std::uint64_t a = 0; a < n; ++a) { double s = 0; for (int k = 0; k < ncols[a]; ++k) s += vals[off + k] * v[cols[off + k]]; off += ncols[a]; out[a] = s; }
        };
        matvec(x, q); double bn = 0; for (std::uint64_t a = 0; a < n; ++a) { r[a] = rhs[a] - q[a]; bn += rhs[a] * rhs[a]; }
        bn = std::sqrt(bn);
        for (std::uint64_t a = 0; a < n; ++a) { z[a] = r[a] / diag[a]; p[a] = z[a]; }
        double rz = 0; for (std::uint64_t a = 0; a < n; ++a) rz += r[a] * z[a];
        int it = 0;
        for (; it < 1000; ++it) {
            double rn = 0; for (auto v : r) rn += v * v;
            if (std::sqrt(rn) <= rel * bn) break;
            matvec(p, q); double pq = 0; for (std::uint64_t a = 0; a < n; ++a) pq += p[a] * q[a];
            double al = rz / pq;
            for (std::uint64_t a = 0; a < n; ++a) { x[a] += al * p[a]; r[a] -= al * q[a]; z[a] = r[a] / diag[a]; }
            double rz2 = 0; for (std::uint64_t a = 0; a < n; ++a) rz2 += r[a] * z[a];
            for (std::uint64_t a = 0; a < n; ++a) p[a] = z[a] + rz2 / rz * p[a];
            rz = rz2;
        }
        std::printf("Jacobi-PCG serial: %d iterations, %.1f ms (%.2f ms an iteration)\n", it, secs(t) * 1e3, secs(t) * 1e3 / std::max(it, 1));
    }
    HYPRE_Init();
    HYPRE_IJMatrix A; HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &A);
    HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(A, ncols.data());
    HYPRE_IJVector b, xv;
    for (int trial = 0; trial < 6; ++trial) {
        const int relax[6] = {6, 6, 18, 18, 0, 8};
        auto t0 = clk::now();
        HYPRE_IJMatrixInitialize(A);
        std::vector<HYPRE_BigInt> bcols(cols.begin(), cols.end());
        HYPRE_IJMatrixSetValues(A, n, ncols.data(), rows.data(), bcols.data(), vals.data());
        HYPRE_IJMatrixAssemble(A);
        HYPRE_ParCSRMatrix par; HYPRE_IJMatrixGetObject(A, (void**)&par);
        HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &b); HYPRE_IJVectorSetObjectType(b, HYPRE_PARCSR); HYPRE_IJVectorInitialize(b);
        HYPRE_IJVectorSetValues(b, n, rows.data(), rhs.data()); HYPRE_IJVectorAssemble(b);
        HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &xv); HYPRE_IJVectorSetObjectType(xv, HYPRE_PARCSR); HYPRE_IJVectorInitialize(xv);
        HYPRE_IJVectorSetValues(xv, n, rows.data(), x0.data()); HYPRE_IJVectorAssemble(xv);
        HYPRE_ParVector pb, px; HYPRE_IJVectorGetObject(b, (void**)&pb); HYPRE_IJVectorGetObject(xv, (void**)&px);
        double tassemble = secs(t0);
        HYPRE_Solver pcg, amg;
        HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
        HYPRE_PCGSetTol(pcg, rel); HYPRE_PCGSetTwoNorm(pcg, 1); HYPRE_PCGSetMaxIter(pcg, 500);
        HYPRE_BoomerAMGCreate(&amg);
        HYPRE_BoomerAMGSetMaxIter(amg, 1); HYPRE_BoomerAMGSetTol(amg, 0);
        HYPRE_BoomerAMGSetRelaxType(amg, relax[trial]); if (relax[trial]==0) HYPRE_BoomerAMGSetRelaxWt(amg, 0.6); HYPRE_BoomerAMGSetNumSweeps(amg, 1);
        HYPRE_BoomerAMGSetCoarsenType(amg, 8);
        HYPRE_BoomerAMGSetInterpType(amg, 6); HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
        HYPRE_BoomerAMGSetStrongThreshold(amg, 0.5);
        HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
        HYPRE_BoomerAMGSetPrintLevel(amg, 0);
        HYPRE_PCGSetPrecond(pcg, (HYPRE_PtrToSolverFcn)HYPRE_BoomerAMGSolve, (HYPRE_PtrToSolverFcn)HYPRE_BoomerAMGSetup, amg);
        auto t1 = clk::now();
        HYPRE_ParCSRPCGSetup(pcg, par, pb, px);
        double tsetup = secs(t1);
        auto t2 = clk::now();
        HYPRE_ParCSRPCGSolve(pcg, par, pb, px);
        double tsolve = secs(t2);
        HYPRE_Int its; double res; HYPRE_PCGGetNumIterations(pcg, &its); HYPRE_PCGGetFinalRelativeResidualNorm(pcg, &res);
        std::printf("relax %d AMG-PCG coarsen %s theta %.2f: assemble %.1f ms, setup %.1f ms, solve %.1f ms, %d iterations, residual %.3g\n",
                    relax[trial], "PMIS", 0.5, tassemble * 1e3, tsetup * 1e3, tsolve * 1e3, (int)its, res);
        HYPRE_BoomerAMGDestroy(amg); HYPRE_ParCSRPCGDestroy(pcg);
        HYPRE_IJVectorDestroy(b); HYPRE_IJVectorDestroy(xv);
    }
    HYPRE_IJMatrixDestroy(A);
    HYPRE_Finalize();
    MPI_Finalize();
}
