// SPDX-License-Identifier: MIT
// peers-cxx.cpp -- Eigen and GLM as their users write a rotation about a
// line through a point, for bench/ and audit/ (see peers-cxx.h).
#include "peers-cxx.h"

#include <Eigen/Geometry>
#include <glm/gtc/matrix_transform.hpp>

namespace {

template <typename T, typename Transform>
void eigen_line(T m[4][4], T a, T b, T c, T u, T v, T w, T theta)
{
	typedef Eigen::Matrix<T, 3, 1> Vec;
	typedef Eigen::Translation<T, 3> Translation;
	const Vec p(a, b, c);
	const Transform t = Translation(p) * Eigen::AngleAxis<T>(theta, Vec(u, v, w)) * Translation(-p);
	const Eigen::Matrix<T, 4, 4> &x = t.matrix();
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			m[i][j] = x(i, j);
}

template <typename T, typename Mat, typename Vec>
void glm_line(T m[4][4], T a, T b, T c, T u, T v, T w, T theta)
{
	const Vec p(a, b, c);
	const Mat x = glm::translate(Mat(1), p) * glm::rotate(Mat(1), theta, Vec(u, v, w)) * glm::translate(Mat(1), -p);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			m[i][j] = x[j][i];   // GLM is column-major: x[column][row]
}

} // namespace

extern "C" void peer_eigen_line(double m[4][4], double a, double b, double c, double u, double v, double w,
				double theta)
{
	eigen_line<double, Eigen::Affine3d>(m, a, b, c, u, v, w, theta);
}

extern "C" void peer_eigen_linef(float m[4][4], float a, float b, float c, float u, float v, float w,
				 float theta)
{
	eigen_line<float, Eigen::Affine3f>(m, a, b, c, u, v, w, theta);
}

extern "C" void peer_eigen_axis(double m[3][3], double u, double v, double w, double theta)
{
	const Eigen::Matrix3d x = Eigen::AngleAxisd(theta, Eigen::Vector3d(u, v, w)).toRotationMatrix();
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m[i][j] = x(i, j);
}

extern "C" void peer_glm_line(double m[4][4], double a, double b, double c, double u, double v, double w,
			      double theta)
{
	glm_line<double, glm::dmat4, glm::dvec3>(m, a, b, c, u, v, w, theta);
}

extern "C" void peer_glm_linef(float m[4][4], float a, float b, float c, float u, float v, float w, float theta)
{
	glm_line<float, glm::mat4, glm::vec3>(m, a, b, c, u, v, w, theta);
}
