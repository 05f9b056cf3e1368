// SPDX-License-Identifier: MIT
// regen-cuda -- output of `axisrot-gen c --qualifier '__host__ __device__'`
// compiles for the device (a kernel calls it) and, on the host, equals the
// library.  Nothing here needs a GPU: the kernel is compiled, not launched.
#include <cstdio>

#include "axisrot.h"
#include "sim_rot.h"

__global__ void rotate_points(float (*p)[3], int n, float a, float b, float c, float u, float v,
                              float w, float theta)
{
	int i = blockIdx.x * blockDim.x + threadIdx.x;
	if (i < n)
		sim_line_point_unitf(p[i], p[i][0], p[i][1], p[i][2], a, b, c, u, v, w, theta);
}

int main()
{
	float m[4][4], l[4][4], p[3], q[3];
	int bad = 0;
	sim_line_matrix_unitf(m, 1, 2, 3, 0.6f, 0.8f, 0, 0.7f);
	axisrot_line_matrix_unitf(l, 1, 2, 3, 0.6f, 0.8f, 0, 0.7f);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			bad |= m[i][j] != l[i][j];
	{
		double pd[3], qd[3];
		sim_line_point_unit(pd, 4, 5, 6, 1, 2, 3, 0.6, 0.8, 0, 0.7);
		axisrot_line_point_unit(qd, 4, 5, 6, 1, 2, 3, 0.6, 0.8, 0, 0.7);
		bad |= pd[0] != qd[0] || pd[1] != qd[1] || pd[2] != qd[2];
	}
	sim_line_point_unitf(p, 4, 5, 6, 1, 2, 3, 0.6f, 0.8f, 0, 0.7f);
	axisrot_line_point_unitf(q, 4, 5, 6, 1, 2, 3, 0.6f, 0.8f, 0, 0.7f);
	bad |= p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
	std::printf("regen-cuda: host results %s the library's\n", bad ? "DIFFER from" : "equal");
	return bad;
}
