# SPDX-License-Identifier: MIT
# axisrot -- rotation about an arbitrary axis or line, after G. Murray.
#
#   make              set up, build the generator, regenerate and prove the
#                     formula code, build the library
#   make check        everything make does, then every check and test
#   make test         the test suites against the committed src/ alone
#   make regen        rewrite the generated files in src/ that changed
#   make check-sanitize   the suites under -fsanitize=address,undefined; TSan,
#                         MSan (clang), static, PIE and shared links
#   make install PREFIX=/usr/local    make uninstall
#
# Plain GNU make; override CC, CFLAGS, PREFIX on the command line.

CC ?= cc
CFLAGS ?= -O2 -g
PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
CMAKEDIR ?= $(LIBDIR)/cmake/axisrot
DATADIR ?= $(PREFIX)/share/axisrot
MANDIR ?= $(PREFIX)/share/man
# the version, in one place: gen/version.h
VERSION := $(shell sed -n 's/^\#define AXISROT_VERSION_STRING "\(.*\)"/\1/p' gen/version.h)
# axisrot.pc.in filled in: for $(B)/axisrot.pc, and at install time with
# the PREFIX make install is given
PC_SED = sed -e 's|@PREFIX@|$(PREFIX)|; s|@LIBDIR@|$(LIBDIR)|; s|@INCLUDEDIR@|$(INCLUDEDIR)|; s|@VERSION@|$(VERSION)|'
VALGRIND ?= valgrind
# as many jobs at a time as there are processors, unless the command line
# says (make -j1, make -j8); a sub-make shares the top one's jobs.  Not
# with clean among the goals: make clean all must clean first.
NPROC := $(shell getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
ifeq ($(MAKELEVEL)$(filter clean,$(MAKECMDGOALS)),0)
MAKEFLAGS += -j$(NPROC)
endif

WARN = -std=c11 -Wall -Wextra -pedantic -Werror=implicit-function-declaration
# every object records the headers it includes (build/**/*.d)
DEPFLAGS = -MMD -MP
COMPILE = $(CC) $(WARN) $(DEPFLAGS) $(CPPFLAGS) $(CFLAGS)
DEB_PACKAGES = libgmp-dev libmpfr-dev check pkg-config valgrind libcglm-dev libeigen3-dev libglm-dev \
	libsleef-dev g++ cmake mandoc gappa
PKGS = gmp mpfr check
B = build

PRECISIONS = double float long-double
GEN_SRC = $(wildcard gen/*.c)
GEN_OBJ = $(GEN_SRC:gen/%.c=$(B)/gen/%.o)
GEN_LIB_OBJ = $(filter-out $(B)/gen/main.o,$(GEN_OBJ))
GENERATED = $(PRECISIONS:%=src/gen-%.c)
LIB_SRC = $(GENERATED) src/strerror.c
# one object set, position-independent, for both the static and the shared
# library
LIB_OBJ = $(LIB_SRC:src/%.c=$(B)/lib/%.o)
DATA = gen/murray.txt
# the files build-aux/regen.sh writes, and what they are made from
REGEN_OUT = src/axisrot.h tests/catalog.h docs/functions.md $(GENERATED) docs/derivation.md \
	docs/derivation.tex docs/derivation-body.tex docs/bounds.md $(wildcard tests/golden/*)
REGEN_IN = $(DATA) gen/published.txt src/axisrot.h.in build-aux/regen.sh docs/bounds.tsv docs/gappa.tsv

TESTS = t-engine t-cases t-status t-line t-axis t-elementary t-degrees t-jacobian t-extremes t-symmetry
TEST_SUPPORT = tests/reference.c tests/reference-dual.c tests/rng.c tests/measure.c
TEST_SUPPORT_OBJ = $(TEST_SUPPORT:tests/%.c=$(B)/tests/obj/%.o)
TEST_BIN = $(TESTS:%=$(B)/tests/%)

MEASURED = t-line t-axis t-elementary t-degrees t-jacobian

# keep the objects of the tests, the audit and the benchmark
.SECONDARY:

.PHONY: all deps regen check-regen verify proved-bounds gappa-bounds prove-bounds search check-gappa check-fpcore test check check-sanitize check-parallel check-compile install dist distcheck \
	uninstall clean measure bounds testing-doc docs bench audit

all: $(B)/axisrot-gen $(B)/regen.stamp $(B)/verify.log $(B)/libaxisrot.a $(B)/libaxisrot.so $(B)/axisrot.pc
	@echo "make: built the generator, proved and checked src/ against gen/murray.txt,"
	@echo "      built $(B)/libaxisrot.a and $(B)/libaxisrot.so; next: make check"

# The Debian packages: installed (or the command printed) before anything
# is compiled.  An order-only prerequisite: touching deps.sh runs it again
# but recompiles nothing.
$(B)/.deps: build-aux/deps.sh | $(B)
	@build-aux/deps.sh $(DEB_PACKAGES)
	@touch $@

BUILD_DIRS = $(B) $(B)/gen $(B)/lib $(B)/tests $(B)/tests/obj $(B)/audit $(B)/bench
$(BUILD_DIRS):
	@mkdir -p $@

-include $(wildcard $(B)/gen/*.d $(B)/lib/*.d $(B)/tests/*.d $(B)/tests/obj/*.d $(B)/audit/*.d $(B)/bench/*.d)

# ---- the generator
$(B)/gen/%.o: gen/%.c | $(B)/gen $(B)/.deps
	$(COMPILE) -c $< -o $@

$(B)/axisrot-gen: $(GEN_OBJ)
	$(CC) $(CFLAGS) $(LDFLAGS) $^ -o $@ $$(pkg-config --libs mpfr gmp) -lm

# Committed output must be current: regenerate into build/ and compare
# (once for each change of the generator or its inputs).
$(B)/regen.stamp: $(B)/axisrot-gen $(REGEN_IN) $(REGEN_OUT)
	@build-aux/regen.sh $(B)/axisrot-gen check
	@echo "check-regen: the generated files match what gen/murray.txt derives"
	@touch $@
check-regen:
	@build-aux/regen.sh $(B)/axisrot-gen check
	@echo "check-regen: the generated files match what gen/murray.txt derives"

regen: $(B)/axisrot-gen
	@build-aux/regen.sh $(B)/axisrot-gen write
	@echo "regen: the generated files are current"

verify: $(B)/axisrot-gen
	$(B)/axisrot-gen verify $(DATA) gen/published.txt

# The proved bounds (docs/bounds.md): minutes of branch and bound, so not
# part of make regen; make check checks that each row is still the code's.
# A row's fingerprint holds the analysis's own source (bound.c, affine.c,
# and the helpers with their error analysis: dd.c, dd-bound.c, the fast
# style's sine and cosine in fast-trig.c, the products fused by fma in
# fma.c), so that changing it makes every row stale.
BOUND_ENGINE_SRC = gen/bound.c gen/affine.c gen/affine.h gen/bound.h gen/dd-bound.c gen/dd-bound.h gen/dd.c \
	gen/deg-bound.c gen/deg-bound.h gen/fast-trig.c gen/fast-trig.h gen/fma.c gen/fma.h
$(B)/gen/bound-table.o: $(BOUND_ENGINE_SRC)
BOUND_ENGINE_HASH = -DBOUND_ENGINE_HASH=$$(cat $(BOUND_ENGINE_SRC) | cksum | cut -d' ' -f1)ul
$(B)/gen/bound-table.o: CPPFLAGS += $(BOUND_ENGINE_HASH)
proved-bounds: $(B)/axisrot-gen
	$(B)/axisrot-gen bounds --format tsv -o docs/bounds.tsv $(DATA)
	@build-aux/regen.sh $(B)/axisrot-gen write

# The Gappa certificates (docs/bounds.md, "Gappa certificates").  make
# gappa-bounds asks Gappa for its own enclosure of every output of every
# function with a bound (minutes) and writes what it found, 20% larger (its
# search varies by up to 16% with where its terms lie in memory), into
# docs/gappa.tsv; make prove-bounds writes the scripts that state those
# bounds and has Gappa prove every one (build-aux/gappa-run.sh), and fails
# if one is not; make check proves a stated subset (GAPPA_QUICK), CI all.
GAPPA_SELECT = --type double,float,long-double --style paper,fast,accurate
GAPPA_QUICK = --only axis_matrix,rx,xyz --type double --style paper
# and T_z's: in double, its double-word square root of a sum of squares,
# which can be 0, within its error relative to the exact one; in float,
# computed in double, libm's hypot of a hypot's result
GAPPA_QUICK_STEPS = --only t_z --type double,float
# and three of the Jacobian about a line's: in the accurate style, an entry
# of R from a double-word that I - R reads too, and that entry of I - R; in
# the fast style, a derivative in the direction
GAPPA_QUICK_JACOBIAN = line_point_jacobian-double-accurate-p3-u line_point_jacobian-double-accurate-p6-u \
	line_point_jacobian-double-fast-p31-w
gappa-bounds: $(B)/axisrot-gen $(B)/.deps
	rm -rf $(B)/gappa-find && mkdir -p $(B)/gappa-find
	$(B)/axisrot-gen gappa $(GAPPA_SELECT) -o $(B)/gappa-find $(DATA)
	build-aux/gappa-run.sh $(B)/gappa-find
	awk -f build-aux/gappa-number.awk -f build-aux/gappa-table.awk -v banner='make gappa-bounds' $(B)/gappa-find/*.g.out > docs/gappa.tsv.new
	mv docs/gappa.tsv.new docs/gappa.tsv
	$(MAKE) --no-print-directory prove-bounds
	@build-aux/regen.sh $(B)/axisrot-gen write
prove-bounds: $(B)/axisrot-gen $(B)/.deps
	rm -rf $(B)/gappa && mkdir -p $(B)/gappa
	$(B)/axisrot-gen gappa $(GAPPA_SELECT) --certified docs/gappa.tsv -o $(B)/gappa $(DATA)
	build-aux/gappa-run.sh $(B)/gappa
check-gappa: $(B)/.deps
	rm -rf $(B)/gappa-quick $(B)/gappa-jacobian && mkdir -p $(B)/gappa-quick $(B)/gappa-jacobian
	$(B)/axisrot-gen gappa $(GAPPA_QUICK) --certified docs/gappa.tsv -o $(B)/gappa-quick $(DATA)
	$(B)/axisrot-gen gappa $(GAPPA_QUICK_STEPS) --certified docs/gappa.tsv -o $(B)/gappa-quick $(DATA)
	$(B)/axisrot-gen gappa --only line_point_jacobian --type double --style accurate,fast --certified docs/gappa.tsv \
	  -o $(B)/gappa-jacobian $(DATA)
	cp $(patsubst %,$(B)/gappa-jacobian/%.g,$(GAPPA_QUICK_JACOBIAN)) $(B)/gappa-quick
	rm -rf $(B)/gappa-jacobian
	build-aux/gappa-run.sh $(B)/gappa-quick

# make proves every identity once, and says so; the full list is in the log
$(B)/verify.log: $(B)/axisrot-gen $(DATA) gen/published.txt
	@$(B)/axisrot-gen verify $(DATA) gen/published.txt > $@.new || { grep -v '^proved' $@.new; rm -f $@.new; exit 1; }
	@mv $@.new $@
	@tail -n 1 $@

# ---- the library
$(B)/lib/%.o: src/%.c | $(B)/lib $(B)/.deps
	$(COMPILE) -fPIC -Isrc -c $< -o $@

$(B)/libaxisrot.a: $(LIB_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(B)/libaxisrot.so: $(LIB_OBJ)
	$(CC) $(CFLAGS) -shared -Wl,-soname,libaxisrot.so.0 $(LDFLAGS) $^ -o $@ -lm

$(B)/axisrot.pc: axisrot.pc.in Makefile | $(B)
	$(PC_SED) $< > $@

# ---- tests
TEST_CFLAGS = $(WARN) $(DEPFLAGS) $(CPPFLAGS) $(CFLAGS) -Isrc -Itests $$(pkg-config --cflags $(PKGS))
TEST_LIBS = $$(pkg-config --libs mpfr gmp check) -lm

$(B)/tests/obj/%.o: tests/%.c | $(B)/tests/obj $(B)/.deps
	$(CC) $(TEST_CFLAGS) -c $< -o $@

$(B)/tests/t-engine: tests/t-engine.c $(GEN_LIB_OBJ) | $(B)/tests
	$(CC) $(TEST_CFLAGS) -Igen $(LDFLAGS) tests/t-engine.c $(GEN_LIB_OBJ) -o $@ $(TEST_LIBS)

$(B)/tests/%: tests/%.c $(TEST_SUPPORT_OBJ) $(B)/libaxisrot.a | $(B)/tests
	$(CC) $(TEST_CFLAGS) $(LDFLAGS) $< $(TEST_SUPPORT_OBJ) -o $@ $(B)/libaxisrot.a $(TEST_LIBS)

# FPCore read back (tests/sexp.c) and evaluated in MPFR against the library
$(B)/tests/t-fpcore: tests/t-fpcore.c $(B)/tests/obj/sexp.o $(TEST_SUPPORT_OBJ) $(B)/libaxisrot.a | $(B)/tests
	$(CC) $(TEST_CFLAGS) $(LDFLAGS) $< $(B)/tests/obj/sexp.o $(TEST_SUPPORT_OBJ) -o $@ $(B)/libaxisrot.a $(TEST_LIBS)
$(B)/axisrot.fpcore: $(B)/axisrot-gen $(DATA)
	$(B)/axisrot-gen fpcore -o $@ $(DATA)

# The double-word helpers, from a generated header, twice: Dekker's
# products and fma's; and, from the fast style, its sine and cosine, of
# radians and (rx_deg's, axis_matrix_deg's) of degrees, by fma and
# (--no-fma) not.
$(B)/tests/dd-helpers.h: $(B)/axisrot-gen $(DATA) | $(B)/tests
	$(B)/axisrot-gen c --header-only --type double,long-double --only axis_matrix,rx_deg,axis_matrix_deg \
	  --style accurate --style fast --prefix tdd_ -o $@ $(DATA)
$(B)/tests/dd-helpers-nofma.h: $(B)/axisrot-gen $(DATA) | $(B)/tests
	$(B)/axisrot-gen c --header-only --type double --only axis_matrix,rx_deg,axis_matrix_deg --style fast --no-fma --prefix tdn_ \
	  -o $@ $(DATA)

# t-dd also holds the helpers to their proved bounds (gen/dd-bound.c, dd.c)
$(B)/tests/t-dd: tests/t-dd.c tests/dd-body.h $(B)/tests/dd-helpers.h $(B)/tests/dd-helpers-nofma.h $(B)/tests/obj/rng.o $(GEN_LIB_OBJ)
	$(CC) $(TEST_CFLAGS) -I$(B)/tests -Igen $(LDFLAGS) tests/t-dd.c $(B)/tests/obj/rng.o $(GEN_LIB_OBJ) -o $@ $(TEST_LIBS)

$(B)/tests/t-dd-fma: tests/t-dd.c tests/dd-body.h $(B)/tests/dd-helpers.h $(B)/tests/dd-helpers-nofma.h $(B)/tests/obj/rng.o $(GEN_LIB_OBJ)
	$(CC) $(TEST_CFLAGS) -DAXISROT__FMA -I$(B)/tests -Igen $(LDFLAGS) tests/t-dd.c $(B)/tests/obj/rng.o $(GEN_LIB_OBJ) -o $@ $(TEST_LIBS)

test: $(B)/.deps $(TEST_BIN) $(B)/tests/t-dd $(B)/tests/t-dd-fma
	@fail=0; for t in $(TEST_BIN) $(B)/tests/t-dd $(B)/tests/t-dd-fma; do $$t || fail=1; done; exit $$fail

# The measuring suites with AXISROT_MEASURE=1: every maximum, nothing fails.
measure: $(MEASURED:%=$(B)/tests/%)
	@mkdir -p $(B)/measure
	@for t in $(MEASURED); do AXISROT_MEASURE=1 $(B)/tests/$$t > $(B)/measure/$$t.measure || exit 1; done

# tests/bounds.h: each bound the measured maximum, rounded up.
AUDIT_QUICK = --samples 40 --seed 20261212 --corpus $(AUDIT_CORPUS)
bounds: measure $(B)/axisrot-audit
	@$(B)/axisrot-audit $(AUDIT_QUICK) --measure 1 > $(B)/measure/audit.measure
	@cat $(MEASURED:%=$(B)/measure/%.measure) $(B)/measure/audit.measure | awk -v proved=docs/bounds.tsv -f build-aux/bounds.awk > $(B)/bounds.h
	@cmp -s $(B)/bounds.h tests/bounds.h || cp $(B)/bounds.h tests/bounds.h
	@echo "bounds: tests/bounds.h is current"

# docs/testing.md: the text of build-aux/testing.md.in and the measured tables.
testing-doc: measure
	@{ sed '/^@TABLES@$$/,$$d' build-aux/testing.md.in; \
	   awk -f build-aux/testing-doc.awk $(MEASURED:%=$(B)/measure/%.measure); \
	   sed '1,/^@TABLES@$$/d' build-aux/testing.md.in; } > $(B)/testing.md
	@cmp -s $(B)/testing.md docs/testing.md || cp $(B)/testing.md docs/testing.md
	@echo "testing-doc: docs/testing.md is current"

# The real peers, Eigen and GLM (Debian's libeigen3-dev, libglm-dev): one
# C++ translation unit behind C functions, for the benchmark and the audit.
CXX ?= g++
$(B)/bench/peers-cxx.o: bench/peers-cxx.cpp bench/peers-cxx.h | $(B)/bench $(B)/.deps
	$(CXX) -std=c++17 -Wall -Wextra -pedantic $(DEPFLAGS) $(CXXFLAGS) -O2 $$(pkg-config --cflags eigen3) \
	  -Ibench -c $< -o $@

# The benchmark: every function beside the floors (libm's and SLEEF's
# sin/cos, memcpy) and the peers (cglm, Eigen, GLM); writes
# docs/performance.md.  Timings vary from run to run: nothing asserts on them.
$(B)/axisrot-bench: bench/bench.c $(B)/libaxisrot.a $(B)/bench/peers-cxx.o $(B)/bench/fast-trig.h $(B)/bench/dd-trig.h \
	  | $(B)/.deps
	$(COMPILE) -MF $(B)/bench.d -Isrc -Itests -Ibench -I$(B)/bench $(LDFLAGS) bench/bench.c $(B)/bench/peers-cxx.o -o $@ \
	  $(B)/libaxisrot.a $$(pkg-config --cflags --libs cglm sleef) -lstdc++ -lm
-include $(wildcard $(B)/bench.d)
# the fast style's sin and cos helper, a floor of its own: from a header of
# one fast function that takes it
$(B)/bench/fast-trig.h: $(B)/axisrot-gen $(DATA) | $(B)/bench
	$(B)/axisrot-gen c --header-only --only rx --style fast --prefix bft_ -o $@ $(DATA)
# and the accurate style's double-word one
$(B)/bench/dd-trig.h: $(B)/axisrot-gen $(DATA) | $(B)/bench
	$(B)/axisrot-gen c --header-only --only axis_matrix --style accurate --type double --prefix bdd_ -o $@ $(DATA)

# docs/performance.svg joins the timings with the audit's maxima
# (docs/accuracy-maxima.tsv, from make audit).
bench: $(B)/.deps $(B)/.deps-gnuplot $(B)/axisrot-bench
	$(B)/axisrot-bench --markdown docs/performance.md --plot docs/accuracy-maxima.tsv $(B)/performance.tsv
	gnuplot -e "data='$(B)/performance.tsv'; out='docs/performance.svg'" build-aux/performance.gp
	@echo "bench: wrote docs/performance.md and docs/performance.svg"

# The accuracy audit: every function against MPFR over named domains,
# with the peers; writes docs/accuracy.md and docs/accuracy-*.svg.
AUDIT_SAMPLES ?= 2000
# the inputs make search climbed to: the audit's domain "searched"
AUDIT_CORPUS = docs/worst-inputs.tsv
AUDIT_OBJ = $(B)/audit/audit.o $(B)/audit/search.o $(B)/audit/subjects.o $(B)/tests/obj/reference.o $(B)/tests/obj/reference-dual.o
$(B)/audit/%.o: audit/%.c | $(B)/audit $(B)/.deps
	$(COMPILE) -Isrc -Itests -Iaudit -Ibench $$(pkg-config --cflags mpfr gmp cglm) -c $< -o $@
$(B)/axisrot-audit: $(AUDIT_OBJ) $(B)/bench/peers-cxx.o $(B)/libaxisrot.a
	$(CC) $(CFLAGS) $(LDFLAGS) $(AUDIT_OBJ) $(B)/bench/peers-cxx.o -o $@ $(B)/libaxisrot.a \
	  $$(pkg-config --libs mpfr gmp cglm) -lstdc++ -lm -lpthread

# The search for the inputs of the largest errors (audit/search.c), for
# every function, type and style: about 17 minutes on two cores; writes the
# corpus the audit measures as its domain "searched", going on from the
# one there (each row climbs again, and stays where the search finds
# nothing worse).  Any inputs are valid there, so the corpus stays usable
# when the code changes; run it again to look further (SEARCH_SEED another
# seed).
SEARCH_SEED ?= 20261224
search: $(B)/axisrot-audit
	$(B)/axisrot-audit search --seed $(SEARCH_SEED) --steps 1250 --from $(AUDIT_CORPUS) -o $(AUDIT_CORPUS)

audit: $(B)/.deps $(B)/.deps-gnuplot $(B)/axisrot-audit
	$(B)/axisrot-audit --samples $(AUDIT_SAMPLES) --corpus $(AUDIT_CORPUS) --proved docs/bounds.tsv \
	  --certified docs/gappa.tsv --markdown docs/accuracy.md --maxima docs/accuracy-maxima.tsv
	@for t in double float long-double; do \
	  $(B)/axisrot-audit sweep --type $$t > $(B)/sweep-$$t.tsv && \
	  gnuplot -e "data='$(B)/sweep-$$t.tsv'; out='docs/accuracy-$$t.svg'; type='$$t'" build-aux/accuracy.gp || exit 1; done
	@printf '\n## Error against theta\n\n' >> docs/accuracy.md
	@for t in double float long-double; do printf '![%s](accuracy-%s.svg)\n\n' $$t $$t >> docs/accuracy.md; done
	@echo "audit: wrote docs/accuracy.md and docs/accuracy-*.svg"
$(B)/.deps-gnuplot: build-aux/deps.sh | $(B)
	@build-aux/deps.sh gnuplot-nox
	@touch $@

# The derivation as a PDF (pdflatex from Debian's texlive packages).
docs: $(B)/derivation.pdf
$(B)/derivation.pdf: docs/derivation.tex docs/derivation-body.tex $(B)/.deps-tex
	@mkdir -p $(B)/tex
	cd $(B)/tex && pdflatex -interaction=nonstopmode -halt-on-error ../../docs/derivation.tex > pdflatex.log \
	  && pdflatex -interaction=nonstopmode -halt-on-error ../../docs/derivation.tex > pdflatex.log \
	  || { tail -30 pdflatex.log; exit 1; }
	@if grep -n 'Overfull \\hbox' $(B)/tex/pdflatex.log; then echo "docs: a line runs off the page"; exit 1; fi
	@# the body \input into a host paper, in article and article,twocolumn:
	@# no overfull box, and \eqref{axisrot:ANCHOR} resolved
	@for opt in "" twocolumn; do \
	  printf '\\documentclass[%s]{article}\n\\usepackage{amsmath}\n\\begin{document}\nSee \\eqref{axisrot:unit-line-matrix}.\n\\input{derivation-body}\n\\end{document}\n' "$$opt" \
	    > $(B)/tex/host.tex && cp docs/derivation-body.tex $(B)/tex/ && \
	  (cd $(B)/tex && pdflatex -interaction=nonstopmode -halt-on-error host.tex > host.log 2>&1 \
	    && pdflatex -interaction=nonstopmode -halt-on-error host.tex > host.log 2>&1) \
	    || { tail -20 $(B)/tex/host.log; exit 1; }; \
	  if grep -n 'Overfull' $(B)/tex/host.log; then echo "docs: the body overflows in article [$$opt]"; exit 1; fi; \
	  if grep -n 'undefined' $(B)/tex/host.log; then echo "docs: \\eqref{axisrot:...} unresolved in article [$$opt]"; exit 1; fi; \
	done
	cp $(B)/tex/derivation.pdf $@
	@echo "docs: built $@; the body fits article and article,twocolumn with no overfull box"
$(B)/.deps-tex: build-aux/deps.sh | $(B)
	@build-aux/deps.sh texlive-latex-base texlive-latex-recommended texlive-pictures
	@touch $@

# make check: each part a target of its own, run as many at a time as
# there are processors, each one's output together (-O).
CHECK_PARTS = check-suites check-verify check-gen-cli check-products check-printer check-gen-input \
	check-gen-output check-compile-quick check-conventions check-bench-quick check-audit-cli check-install \
	check-doc-examples check-audit-bounds check-valgrind check-proved-bounds check-fpcore check-gappa
check: all $(B)/.deps $(TEST_BIN) $(B)/tests/t-dd $(B)/tests/t-dd-fma $(B)/axisrot-bench $(B)/axisrot-audit \
	$(B)/tests/t-fpcore $(B)/axisrot.fpcore
	@$(MAKE) --no-print-directory -O $(CHECK_PARTS)
	@echo "check: all passed"
check-suites:
	@fail=0; for t in $(TEST_BIN) $(B)/tests/t-dd $(B)/tests/t-dd-fma; do $$t || fail=1; done; exit $$fail
check-verify:
	tests/t-verify.sh $(B)/axisrot-gen $(DATA) gen/published.txt
check-gen-cli:
	tests/t-gen-cli.sh $(B)/axisrot-gen
check-products:
	tests/t-products.sh $(B)/axisrot-gen
check-printer:
	tests/t-printer.sh
check-gen-input:
	tests/t-gen-input.sh
check-gen-output:
	tests/t-gen-output.sh $(B)/axisrot-gen
check-compile-quick:
	tests/t-compile.sh $(B)/axisrot-gen quick
check-conventions:
	tests/t-regen.sh $(B)/axisrot-gen $(B)/libaxisrot.a
check-bench-quick:
	$(B)/axisrot-bench --quick > /dev/null
check-audit-cli:
	tests/t-audit.sh $(B)/axisrot-audit
check-install:
	tests/t-install.sh
check-doc-examples:
	tests/t-doc-examples.sh
check-audit-bounds:
	$(B)/axisrot-audit $(AUDIT_QUICK) --bounds tests/bounds.h --proved docs/bounds.tsv --certified docs/gappa.tsv
check-proved-bounds:
	tests/t-bounds.sh $(B)/axisrot-gen
check-bounds-current:
	$(B)/axisrot-gen bounds --check docs/bounds.tsv $(DATA)
check-fpcore:
	$(B)/tests/t-fpcore $(B)/axisrot.fpcore docs/bounds.tsv
check-valgrind:
	@for cmd in "verify $(DATA) gen/published.txt" "c --type long-double $(DATA)" \
	    "c --header-only --only line_matrix,rx --only t_z --type double,long-double $(DATA)" \
	    "derive --format latex $(DATA) gen/published.txt" "expr --matrix line_point --entry 2 --format latex $(DATA)"; do \
	  $(VALGRIND) -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all \
	    $(B)/axisrot-gen $$cmd > /dev/null || exit 1; done
	@echo "check: valgrind found no error or leak in the generator"
.PHONY: check $(CHECK_PARTS) check-bounds-current

# The suites under ASan and UBSan, each random one on its first
# SANITIZE_SAMPLES samples (make check runs all of them unsanitized); the
# library from 8 threads under TSan
SANITIZE_SAMPLES = 300
check-sanitize: $(B)/libaxisrot.a $(B)/libaxisrot.so
	AXISROT_SAMPLES=$(SANITIZE_SAMPLES) $(MAKE) B=build/sanitize \
	  CFLAGS="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
	  LDFLAGS="-fsanitize=address,undefined" test
	$(MAKE) B=build/tsan CFLAGS="-O1 -g -fsanitize=thread" LDFLAGS="-fsanitize=thread" build/tsan/libaxisrot.a
	$(CC) $(WARN) -O1 -g -fsanitize=thread -Isrc tests/t-threads.c build/tsan/libaxisrot.a -lm -lpthread -o build/tsan/t-threads
	TSAN_OPTIONS=halt_on_error=1 build/tsan/t-threads
	@if command -v clang > /dev/null; then \
	  echo "check-sanitize: clang -fsanitize=memory"; \
	  clang -std=c11 -O1 -g -fsanitize=memory -fsanitize-memory-track-origins -Isrc tests/t-threads.c \
	    $(GENERATED) src/strerror.c -lm -lpthread -o build/tsan/t-msan && build/tsan/t-msan; \
	else echo "check-sanitize: no clang, the MemorySanitizer run is skipped"; fi
	@# the clones' resolvers in every kind of link: static, PIE, shared
	$(CC) $(WARN) -O2 -Isrc tests/t-threads.c $(B)/libaxisrot.a -lm -lpthread -static -o build/tsan/t-static
	build/tsan/t-static
	$(CC) $(WARN) -O2 -fPIE -pie -Isrc tests/t-threads.c $(B)/libaxisrot.a -lm -lpthread -o build/tsan/t-pie
	build/tsan/t-pie
	mkdir -p build/tsan/so && cp $(B)/libaxisrot.so build/tsan/so/libaxisrot.so.0
	$(CC) $(WARN) -O2 -Isrc tests/t-threads.c -Lbuild/tsan/so -l:libaxisrot.so.0 -lm -lpthread -o build/tsan/t-shared
	LD_LIBRARY_PATH=build/tsan/so build/tsan/t-shared

# The whole compile matrix of the emitted code (make check runs a subset):
# gcc and clang in C99, C11, C17, g++ in C++11 and C++17, nvcc.
check-compile: $(B)/axisrot-gen
	tests/t-compile.sh $(B)/axisrot-gen
	@# the generator built by clang writes the same files as gcc's: no
	@# output may depend on the order a compiler evaluates arguments in
	@if command -v clang > /dev/null; then \
	  mkdir -p $(B)/clang-gen && \
	  for f in $(GEN_SRC); do clang -std=c11 -O2 -w $(BOUND_ENGINE_HASH) $$(pkg-config --cflags gmp mpfr) -c $$f \
	    -o $(B)/clang-gen/$$(basename $$f .c).o || exit 1; done && \
	  clang $(B)/clang-gen/*.o -o $(B)/clang-gen/axisrot-gen $$(pkg-config --libs gmp mpfr) -lm && \
	  build-aux/regen.sh $(B)/clang-gen/axisrot-gen check && \
	  echo "check-compile: the clang-built generator writes every generated file as committed"; \
	else echo "check-compile: no clang, the clang-built generator is not compared"; fi

# A clean parallel build of a scratch copy of the tree (CI runs this, and
# make distcheck another, as many jobs as processors: make -j from clean
# must work every time).
check-parallel:
	@rm -rf $(B)/parallel && mkdir -p $(B)/parallel && \
	git ls-files -z | xargs -0 cp --parents -t $(B)/parallel && \
	$(MAKE) -C $(B)/parallel -j4 > $(B)/parallel.log 2>&1 \
	  || { tail -20 $(B)/parallel.log; echo "check-parallel: make -j4 from clean failed"; exit 1; }
	@echo "check-parallel: make -j4 from clean: passed"
	@rm -rf $(B)/parallel

# ---- installation
# Everything make install writes, relative to $(DESTDIR): make uninstall
# removes exactly these (and the directories it created, if empty).
INSTALLED = $(BINDIR)/axisrot-gen $(BINDIR)/axisrot-audit \
	$(INCLUDEDIR)/axisrot.h $(LIBDIR)/libaxisrot.a $(LIBDIR)/libaxisrot.so.0 $(LIBDIR)/libaxisrot.so \
	$(PKGCONFIGDIR)/axisrot.pc $(CMAKEDIR)/axisrotConfig.cmake $(CMAKEDIR)/axisrotConfigVersion.cmake \
	$(DATADIR)/murray.txt $(DATADIR)/published.txt \
	$(MANDIR)/man1/axisrot-gen.1 $(MANDIR)/man1/axisrot-audit.1 $(MANDIR)/man3/axisrot.3
# the CMake files find the prefix from their own place: CMAKEDIR relative
# to PREFIX, and LIBDIR and INCLUDEDIR relative to it
rel = $(patsubst $(PREFIX)/%,%,$(1))
install: $(B)/libaxisrot.a $(B)/libaxisrot.so $(B)/axisrot-gen $(B)/axisrot-audit
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(PKGCONFIGDIR) \
	  $(DESTDIR)$(CMAKEDIR) $(DESTDIR)$(DATADIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man3
	install -m 755 $(B)/axisrot-gen $(B)/axisrot-audit $(DESTDIR)$(BINDIR)/
	install -m 644 src/axisrot.h $(DESTDIR)$(INCLUDEDIR)/axisrot.h
	install -m 644 $(B)/libaxisrot.a $(DESTDIR)$(LIBDIR)/libaxisrot.a
	install -m 755 $(B)/libaxisrot.so $(DESTDIR)$(LIBDIR)/libaxisrot.so.0
	ln -sf libaxisrot.so.0 $(DESTDIR)$(LIBDIR)/libaxisrot.so
	$(PC_SED) axisrot.pc.in > $(DESTDIR)$(PKGCONFIGDIR)/axisrot.pc
	sed -e 's|@CMAKE_TO_PREFIX@|'"$$(echo $(call rel,$(CMAKEDIR)) | sed 's|[^/][^/]*|..|g')"'|' \
	  -e 's|@LIB_REL@|$(call rel,$(LIBDIR))|; s|@INCLUDE_REL@|$(call rel,$(INCLUDEDIR))|; s|@VERSION@|$(VERSION)|' \
	  cmake/axisrotConfig.cmake.in > $(DESTDIR)$(CMAKEDIR)/axisrotConfig.cmake
	sed -e 's|@VERSION@|$(VERSION)|' cmake/axisrotConfigVersion.cmake.in > $(DESTDIR)$(CMAKEDIR)/axisrotConfigVersion.cmake
	install -m 644 gen/murray.txt gen/published.txt $(DESTDIR)$(DATADIR)/
	install -m 644 man/axisrot-gen.1 man/axisrot-audit.1 $(DESTDIR)$(MANDIR)/man1/
	install -m 644 man/axisrot.3 $(DESTDIR)$(MANDIR)/man3/

uninstall:
	rm -f $(INSTALLED:%=$(DESTDIR)%)
	-rmdir $(DESTDIR)$(CMAKEDIR) $(DESTDIR)$(DATADIR) 2> /dev/null

# ---- release
# make dist: axisrot-VERSION.tar.gz of the files git tracks (generated ones
# included, so that a build from it needs no regeneration).  make
# distcheck: unpack it, build, make check, install into a scratch prefix
# (tests/t-install.sh: the files, the consumers, the man pages), uninstall.
DIST = axisrot-$(VERSION)
dist:
	@git rev-parse --git-dir > /dev/null 2>&1 || { echo "dist: needs the git checkout (it packs what git tracks)"; exit 1; }
	git ls-files -z | xargs -0 tar --transform 's|^|$(DIST)/|' --owner=0 --group=0 --numeric-owner \
	  --mtime='1970-01-01 00:00Z' --sort=name -cf - | gzip -n > $(DIST).tar.gz
	@echo "dist: wrote $(DIST).tar.gz"

# The tarball's make check: its build (make) proves and compiles what it
# carries; these parts read its data, tables and documents, each in
# seconds.  The tarball holds what git tracks, as a clone does, so the
# rest (the suites, the conventions, the sanitized generator, valgrind,
# Gappa) would run the same code on the same files as a clone's make check.
# (the tarball's bounds current with its code: make check's t-bounds.sh,
# which recomputes some, has run on the same sources)
DISTCHECK_PARTS = check-gen-cli check-products check-printer check-gen-output check-doc-examples \
	check-bounds-current check-fpcore check-audit-cli check-bench-quick
distcheck: dist
	rm -rf $(B)/distcheck && mkdir -p $(B)/distcheck
	tar -xzf $(DIST).tar.gz -C $(B)/distcheck
	$(MAKE) -C $(B)/distcheck/$(DIST)
	$(MAKE) -C $(B)/distcheck/$(DIST) check CHECK_PARTS='$(DISTCHECK_PARTS)'
	cd $(B)/distcheck/$(DIST) && tests/t-install.sh
	rm -rf $(B)/distcheck
	@echo "distcheck: $(DIST).tar.gz builds, passes the parts of make check that read its files, installs, is used and uninstalls cleanly"

clean:
	rm -rf $(B)
