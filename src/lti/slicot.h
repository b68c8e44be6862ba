#pragma once
// The SLICOT routines reckon calls, as the Fortran symbols of Debian's
// libslicot. gfortran passes CHARACTER lengths as hidden trailing size_t
// arguments and LOGICAL as a 4-byte int.
#include <cstddef>

extern "C" {
void sb02od_(const char* dico, const char* jobb, const char* fact, const char* uplo, const char* jobl,
             const char* sort, const int* n, const int* m, const int* p, const double* a, const int* lda,
             const double* b, const int* ldb, const double* q, const int* ldq, const double* r, const int* ldr,
             const double* l, const int* ldl, double* rcond, double* x, const int* ldx, double* alfar,
             double* alfai, double* beta, double* s, const int* lds, double* t, const int* ldt, double* u,
             const int* ldu, const double* tol, int* iwork, double* dwork, const int* ldwork, int* bwork,
             int* info, std::size_t, std::size_t, std::size_t, std::size_t, std::size_t, std::size_t);
}

extern "C" {
// Lyapunov equations (JOB = 'X': solution only): continuous
// op(A)' X + X op(A) = scale C, discrete op(A)' X op(A) - X = scale C; C is
// overwritten by X, A by its Schur form, U by the Schur vectors.
void sb03md_(const char* dico, const char* job, const char* fact, const char* trana, const int* n, double* a,
             const int* lda, double* u, const int* ldu, double* c, const int* ldc, double* scale, double* sep,
             double* ferr, double* wr, double* wi, int* iwork, double* dwork, const int* ldwork, int* info,
             std::size_t, std::size_t, std::size_t, std::size_t);
}

extern "C" {
// Minimal (JOB = 'M'), controllable ('C') or observable ('O') realisation;
// B is LDB x max(M, P) and C is LDC x N with LDC >= max(1, M, P).
void tb01pd_(const char* job, const char* equil, const int* n, const int* m, const int* p, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, int* nr, const double* tol, int* iwork,
             double* dwork, const int* ldwork, int* info, std::size_t, std::size_t);
}

extern "C" {
// LAPACK's real Schur factorisation (JOBVS = 'V': with the Schur vectors;
// SORT = 'N': SELECT and BWORK are not referenced), as SB03MD calls it.
void dgees_(const char* jobvs, const char* sort, int (*select)(const double*, const double*), const int* n, double* a,
            const int* lda, int* sdim, double* wr, double* wi, double* vs, const int* ldvs, double* work,
            const int* lwork, int* bwork, int* info, std::size_t, std::size_t);
}

extern "C" {
// Balancing of the system matrix [A B; C 0] by a diagonal similarity
// (JOB = 'A': all of A, B and C), in place; SCALE returns D's diagonal.
void tb01id_(const char* job, const int* n, const int* m, const int* p, double* maxred, double* a, const int* lda,
             double* b, const int* ldb, double* c, const int* ldc, double* scale, int* info, std::size_t);
}
