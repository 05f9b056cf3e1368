/* SPDX-License-Identifier: MIT */
/* t-threads -- the library from 8 threads at once: every thread computes
   the same seeded inputs with the matrix, point and batch functions, and
   each result must equal, bit for bit, the one computed alone first.  Run
   by make check-sanitize under ThreadSanitizer, which reports any race. */
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "axisrot.h"

#define NTHREADS 8
#define N 2000

static double in[N][7], want[N][16], got[NTHREADS][N][16];

static void compute(double out[16], const double *q)
{
	double m[4][4], p[3], pts[2][3] = {{q[0], q[1], q[2]}, {q[3], q[4], q[5]}};
	axisrot_line_matrix(m, q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
	memcpy(out, m, 12 * sizeof(double));
	axisrot_line_point(p, q[1], q[2], q[0], q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
	out[12] = p[0];
	axisrot_line_points(pts, (const double (*)[3])pts, 2, q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
	out[13] = pts[1][2];
	axisrot_paper_axis_point(p, q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
	out[14] = p[1];
	out[15] = 0;
}

static void *worker(void *arg)
{
	int t = (int)(size_t)arg;
	for (int i = 0; i < N; i++)
		compute(got[t][i], in[(i + 97 * t) % N]);
	return NULL;
}

int main(void)
{
	pthread_t th[NTHREADS];
	unsigned long long s = 20261212;
	int bad = 0;
	for (int i = 0; i < N; i++)
		for (int k = 0; k < 7; k++) {
			s = s * 6364136223846793005ULL + 1442695040888963407ULL;
			in[i][k] = ((double)(s >> 11) / 9007199254740992.0) * 8 - 4;
		}
	for (int i = 0; i < N; i++)
		compute(want[i], in[i]);
	for (int t = 0; t < NTHREADS; t++)
		pthread_create(&th[t], NULL, worker, (void *)(size_t)t);
	for (int t = 0; t < NTHREADS; t++)
		pthread_join(th[t], NULL);
	for (int t = 0; t < NTHREADS; t++)
		for (int i = 0; i < N; i++)
			if (memcmp(got[t][i], want[(i + 97 * t) % N], sizeof want[0]) != 0)
				bad++;
	printf("t-threads: %d threads x %d inputs, %d results differ from the single-threaded ones\n",
	       NTHREADS, N, bad);
	printf("%d passed, %d failed\n", NTHREADS * N - bad, bad);
	return bad != 0;
}
