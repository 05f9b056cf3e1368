/* SPDX-License-Identifier: MIT */
/* t-engine -- the generator's symbolic engine: ring laws, exact division,
   normal forms modulo the side relations, and the article's inverses */
#include <check.h>
#include <stdio.h>
#include <stdlib.h>

#include "article.h"
#include "parse.h"
#include "rat.h"
#include "suite.h"

#define SEED 20261212u
#define ROUNDS 200

static unsigned long rng_state;

static unsigned rnd(unsigned n)
{
	rng_state = rng_state * 6364136223846793005UL + 1442695040888963407UL;
	return (unsigned)(rng_state >> 33) % n;
}

/* A random polynomial in u, v, w, a, C, S with small integer (and some
   halved) coefficients. */
static void random_poly(poly_ptr p)
{
	static const int vars[] = {V_u, V_v, V_w, V_a, V_C, V_S};
	int nterms = 1 + (int)rnd(5);
	poly_t t;
	poly_init(t);
	poly_zero(p);
	for (int k = 0; k < nterms; k++) {
		mono_t m = {{0}};
		mpq_t q;
		mpq_init(q);
		for (int j = 0; j < 3; j++)
			m.e[vars[rnd(6)]] += (unsigned char)rnd(3);
		mpq_set_si(q, (long)rnd(19) - 9, 1 + rnd(2));
		mpq_canonicalize(q);
		poly_set_term(t, &m, q);
		poly_add(p, p, t);
		mpq_clear(q);
	}
	poly_clear(t);
}

static void fail_poly(int iter, const char *law, poly_srcptr a, poly_srcptr b)
{
	fprintf(stderr, "seed %u iteration %d: %s fails for a = ", SEED, iter, law);
	poly_fprint(stderr, a);
	fputs(", b = ", stderr);
	poly_fprint(stderr, b);
	fputc('\n', stderr);
}

START_TEST(ring_laws)
{
	poly_t a, b, c, x, y;
	poly_init(a); poly_init(b); poly_init(c); poly_init(x); poly_init(y);
	rng_state = SEED;
	for (int i = 0; i < ROUNDS; i++) {
		random_poly(a);
		random_poly(b);
		random_poly(c);
		poly_add(x, a, b);
		poly_add(y, b, a);
		if (!poly_equal(x, y)) fail_poly(i, "a+b = b+a", a, b);
		ck_assert(poly_equal(x, y));
		poly_mul(x, a, b);
		poly_mul(y, b, a);
		if (!poly_equal(x, y)) fail_poly(i, "ab = ba", a, b);
		ck_assert(poly_equal(x, y));
		/* (ab)c = a(bc) */
		poly_mul(x, a, b);
		poly_mul(x, x, c);
		poly_mul(y, b, c);
		poly_mul(y, a, y);
		if (!poly_equal(x, y)) fail_poly(i, "(ab)c = a(bc)", a, b);
		ck_assert(poly_equal(x, y));
		/* a(b + c) = ab + ac */
		poly_add(x, b, c);
		poly_mul(x, a, x);
		poly_mul(y, a, b);
		poly_mul(c, a, c);
		poly_add(y, y, c);
		if (!poly_equal(x, y)) fail_poly(i, "a(b+c) = ab+ac", a, b);
		ck_assert(poly_equal(x, y));
		/* a - a = 0, a + (-a) = 0 */
		poly_sub(x, a, a);
		ck_assert(poly_is_zero(x));
		poly_neg(y, a);
		poly_add(y, y, a);
		ck_assert(poly_is_zero(y));
		/* (a+b)^2 = a^2 + 2ab + b^2 */
		poly_add(x, a, b);
		poly_pow_ui(x, x, 2);
		poly_mul(y, a, a);
		poly_mul(c, a, b);
		poly_mul_si(c, c, 2);
		poly_add(y, y, c);
		poly_mul(c, b, b);
		poly_add(y, y, c);
		if (!poly_equal(x, y)) fail_poly(i, "(a+b)^2", a, b);
		ck_assert(poly_equal(x, y));
	}
	poly_clear(a); poly_clear(b); poly_clear(c); poly_clear(x); poly_clear(y);
}
END_TEST

START_TEST(division_round_trips)
{
	poly_t a, b, p, q, one;
	poly_init(a); poly_init(b); poly_init(p); poly_init(q); poly_init(one);
	poly_set_si(one, 1);
	rng_state = SEED + 1;
	for (int i = 0; i < ROUNDS; i++) {
		random_poly(a);
		do
			random_poly(b);
		while (poly_is_zero(b));
		poly_mul(p, a, b);
		if (!poly_divexact(q, p, b) || !poly_equal(q, a))
			fail_poly(i, "(ab)/b = a", a, b);
		ck_assert(poly_divexact(q, p, b));
		ck_assert(poly_equal(q, a));
		if (!poly_is_const(b) && !poly_is_zero(a)) {
			/* ab + 1 is not a multiple of a non-constant b */
			poly_add(p, p, one);
			if (poly_divexact(q, p, b))
				fail_poly(i, "ab+1 not divisible by b", a, b);
			ck_assert(!poly_divexact(q, p, b));
		}
	}
	poly_clear(a); poly_clear(b); poly_clear(p); poly_clear(q); poly_clear(one);
}
END_TEST

/* Parse e, normalize modulo rel, compare with the parsed expected form. */
static void assert_normal_form(const char *e, const char *want, const rel_t *rel)
{
	rat_t x, y;
	rat_init(x);
	rat_init(y);
	ck_assert(parse_expr(x, e, "test", 0));
	ck_assert(parse_expr(y, want, "test", 0));
	rat_normalize(x, rel);
	rat_normalize(y, rel);
	if (!poly_equal(x->num, y->num) || mono_cmp(&x->den, &y->den) != 0) {
		fprintf(stderr, "normal form of %s is ", e);
		rat_fprint(stderr, x);
		fprintf(stderr, ", expected %s\n", want);
	}
	ck_assert(poly_equal(x->num, y->num));
	ck_assert(mono_cmp(&x->den, &y->den) == 0);
	rat_clear(x);
	rat_clear(y);
}

START_TEST(normal_forms)
{
	rel_t g, u;
	rel_init_general(&g);
	rel_init_unit(&u);
	assert_normal_form("C^2 + S^2", "1", &g);
	assert_normal_form("S^3", "S - S*C^2", &g);
	assert_normal_form("r^2 - u^2 - v^2", "0", &g);
	assert_normal_form("l^2", "u^2 + v^2 + w^2", &g);
	assert_normal_form("(u^2 + v^2)/r^2", "1", &g);
	assert_normal_form("(u^2*w + v^2*w + w^3)/l^2", "w", &g);
	assert_normal_form("(u/r)*(u/r) + (v/r)*(v/r)", "1", &g);
	assert_normal_form("(w/l)^2 + (r/l)^2", "1", &g);
	assert_normal_form("u^2 + v^2 + w^2", "1", &u);
	assert_normal_form("l*S", "S", &u);
	assert_normal_form("(2*sh*ch)^2 + (1 - 2*sh^2)^2", "1", &g);
	assert_normal_form("ch^2 - sh^2 - (1 - 2*sh^2)", "0", &g);
	assert_normal_form("(a*r)/r", "a", &g);
	rel_clear(&g);
	rel_clear(&u);
}
END_TEST

START_TEST(article_inverses)
{
	article_t art;
	rel_t g;
	rat_t p[4][4], a[4][4], b[4][4];
	rel_init_general(&g);
	ck_assert(article_read(&art, "gen/murray.txt"));
	ck_assert_int_eq(art.ninverses, 3);
	matrix_init(p);
	matrix_init(a);
	matrix_init(b);
	for (int i = 0; i < art.ninverses; i++) {
		matrix_at_angle(a, art.matrix[art.inverse[i][0]].m, -1);
		matrix_at_angle(b, art.matrix[art.inverse[i][1]].m, -1);
		matrix_mul(p, a, b, &g);
		for (int r = 0; r < 4; r++)
			for (int c = 0; c < 4; c++) {
				ck_assert(rat_is_const(p[r][c]));
				ck_assert_int_eq(poly_is_zero(p[r][c]->num), r != c);
			}
	}
	/* the rotation about the line fixes P1 */
	{
		int line = article_find_product(&art, "line");
		rat_t x;
		rat_init(x);
		ck_assert_int_ge(line, 0);
		article_multiply(p, &art, line, &g);
		/* row 1 applied to (a,b,c,1) is a */
		ck_assert(parse_expr(x, "a", "test", 0));
		{
			rat_t s, t, v;
			rat_init(s); rat_init(t); rat_init(v);
			rat_set(s, p[0][3]);
			parse_expr(v, "a", "t", 0); rat_mul(t, p[0][0], v); rat_add(s, s, t);
			parse_expr(v, "b", "t", 0); rat_mul(t, p[0][1], v); rat_add(s, s, t);
			parse_expr(v, "c", "t", 0); rat_mul(t, p[0][2], v); rat_add(s, s, t);
			ck_assert(rat_equal_mod(s, x, &g));
			rat_clear(s); rat_clear(t); rat_clear(v);
		}
		rat_clear(x);
	}
	matrix_clear(p);
	matrix_clear(a);
	matrix_clear(b);
	article_clear(&art);
	rel_clear(&g);
}
END_TEST

START_TEST(parse_errors)
{
	rat_t x;
	rat_init(x);
	ck_assert(!parse_expr(x, "u/(u+v)", "test", 1));   /* not a monomial */
	ck_assert(!parse_expr(x, "q + 1", "test", 2));     /* unknown symbol */
	ck_assert(!parse_expr(x, "(u", "test", 3));
	ck_assert(!parse_expr(x, "u v", "test", 4));
	rat_clear(x);
}
END_TEST

int main(void)
{
	Suite *s = suite_create("engine");
	TCase *tc = tcase_create("engine");
	tcase_add_test(tc, ring_laws);
	tcase_add_test(tc, division_round_trips);
	tcase_add_test(tc, normal_forms);
	tcase_add_test(tc, article_inverses);
	tcase_add_test(tc, parse_errors);
	suite_add_tcase(s, tc);
	return run_suite(s, CK_FORK_GETENV);
}
