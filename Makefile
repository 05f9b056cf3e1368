# axisrot -- rotation about an arbitrary axis or line, after G. Murray.
#
#   make              set up, build the generator, regenerate and prove the
#                     formula code, build the library
#   make check        everything make does, then every check and test
#   make test         the test suites against the committed src/ alone
#   make regen        rewrite the generated files in src/ that changed
#   make check-sanitize   the suites under -fsanitize=address,undefined
#   make install PREFIX=/usr/local    make uninstall
#
# Plain GNU make; override CC, CFLAGS, PREFIX on the command line.

CC ?= cc
CFLAGS ?= -O2 -g
PREFIX ?= /usr/local
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
VALGRIND ?= valgrind

WARN = -std=c11 -Wall -Wextra -pedantic -Werror=implicit-function-declaration
DEB_PACKAGES = libgmp-dev libmpfr-dev check pkg-config valgrind libcglm-dev
PKGS = gmp mpfr check
B = build

PRECISIONS = double float long-double
GEN_SRC = $(wildcard gen/*.c)
GEN_OBJ = $(GEN_SRC:gen/%.c=$(B)/gen/%.o)
GEN_LIB_OBJ = $(filter-out $(B)/gen/main.o,$(GEN_OBJ))
GENERATED = $(PRECISIONS:%=src/gen-%.c)
LIB_SRC = $(GENERATED) src/strerror.c
LIB_OBJ = $(LIB_SRC:src/%.c=$(B)/lib/%.o)
LIB_PIC = $(LIB_SRC:src/%.c=$(B)/pic/%.o)
DATA = gen/murray.txt

TESTS = t-engine t-cases t-status t-line t-axis t-elementary
TEST_SUPPORT = tests/reference.c tests/rng.c tests/measure.c
TEST_BIN = $(TESTS:%=$(B)/tests/%)

MEASURED = t-line t-axis t-elementary

.PHONY: all deps regen check-regen verify test check check-sanitize install uninstall clean \
	measure bounds testing-doc docs bench audit

all: $(B)/.deps $(B)/axisrot-gen check-regen $(B)/verify.log $(B)/libaxisrot.a $(B)/libaxisrot.so $(B)/axisrot.pc
	@echo "make: built the generator, proved and checked src/ against gen/murray.txt,"
	@echo "      built $(B)/libaxisrot.a and $(B)/libaxisrot.so; next: make check"

$(B)/.deps: build-aux/deps.sh
	@mkdir -p $(B)
	@build-aux/deps.sh $(DEB_PACKAGES)
	@touch $@

# ---- the generator
$(B)/gen/%.o: gen/%.c gen/*.h $(B)/.deps
	@mkdir -p $(@D)
	$(CC) $(WARN) $(CFLAGS) -c $< -o $@

$(B)/axisrot-gen: $(GEN_OBJ)
	$(CC) $(CFLAGS) $^ -o $@ $$(pkg-config --libs mpfr gmp)

# Committed output must be current: regenerate into build/ and compare.
check-regen: $(B)/axisrot-gen $(DATA) gen/published.txt
	@build-aux/regen.sh $(B)/axisrot-gen check
	@echo "check-regen: src/ and docs/derivation.* match what gen/murray.txt derives"

regen: $(B)/axisrot-gen
	@build-aux/regen.sh $(B)/axisrot-gen write
	@echo "regen: src/gen-*.c and docs/derivation.* are current"

verify: $(B)/axisrot-gen
	$(B)/axisrot-gen verify $(DATA) gen/published.txt

# make proves every identity once, and says so; the full list is in the log
$(B)/verify.log: $(B)/axisrot-gen $(DATA) gen/published.txt
	@$(B)/axisrot-gen verify $(DATA) gen/published.txt > $@.new || { grep -v '^proved' $@.new; rm -f $@.new; exit 1; }
	@mv $@.new $@
	@tail -n 1 $@

# ---- the library
$(B)/lib/%.o: src/%.c src/axisrot.h src/axisrot-internal.h $(B)/.deps
	@mkdir -p $(@D)
	$(CC) $(WARN) $(CFLAGS) -Isrc -c $< -o $@

$(B)/pic/%.o: src/%.c src/axisrot.h src/axisrot-internal.h $(B)/.deps
	@mkdir -p $(@D)
	$(CC) $(WARN) $(CFLAGS) -fPIC -Isrc -c $< -o $@

$(B)/libaxisrot.a: $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

$(B)/libaxisrot.so: $(LIB_PIC)
	$(CC) -shared -Wl,-soname,libaxisrot.so.0 $(LDFLAGS) $^ -o $@ -lm

$(B)/axisrot.pc: axisrot.pc.in Makefile
	sed -e 's|@PREFIX@|$(PREFIX)|; s|@LIBDIR@|$(LIBDIR)|; s|@INCLUDEDIR@|$(INCLUDEDIR)|' $< > $@

# ---- tests
TEST_CFLAGS = $(WARN) $(CFLAGS) -Isrc -Itests $$(pkg-config --cflags $(PKGS))
TEST_LIBS = $$(pkg-config --libs mpfr gmp check) -lm

$(B)/tests/t-engine: tests/t-engine.c $(GEN_LIB_OBJ)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) -Igen $^ -o $@ $(TEST_LIBS)

$(B)/tests/%: tests/%.c $(TEST_SUPPORT) tests/*.h $(B)/libaxisrot.a
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $< $(TEST_SUPPORT) -o $@ $(B)/libaxisrot.a $(TEST_LIBS)

# The double-word helpers, from a generated header, twice: Dekker's
# products and fma's.
$(B)/tests/dd-helpers.h: $(B)/axisrot-gen $(DATA)
	@mkdir -p $(@D)
	$(B)/axisrot-gen c --header-only --type double,long-double --only axis_matrix --prefix tdd_ -o $@ $(DATA)

$(B)/tests/t-dd: tests/t-dd.c tests/dd-body.h $(B)/tests/dd-helpers.h tests/rng.c
	$(CC) $(TEST_CFLAGS) -I$(B)/tests tests/t-dd.c tests/rng.c -o $@ $(TEST_LIBS)

$(B)/tests/t-dd-fma: tests/t-dd.c tests/dd-body.h $(B)/tests/dd-helpers.h tests/rng.c
	$(CC) $(TEST_CFLAGS) -DAXISROT__FMA -I$(B)/tests tests/t-dd.c tests/rng.c -o $@ $(TEST_LIBS)

test: $(B)/.deps $(TEST_BIN) $(B)/tests/t-dd $(B)/tests/t-dd-fma
	@fail=0; for t in $(TEST_BIN) $(B)/tests/t-dd $(B)/tests/t-dd-fma; do $$t || fail=1; done; exit $$fail

# The measuring suites with AXISROT_MEASURE=1: every maximum, nothing fails.
measure: $(MEASURED:%=$(B)/tests/%)
	@mkdir -p $(B)/measure
	@for t in $(MEASURED); do AXISROT_MEASURE=1 $(B)/tests/$$t > $(B)/measure/$$t.measure || exit 1; done

# tests/bounds.h: each bound the measured maximum, rounded up.
AUDIT_QUICK = --samples 40 --seed 20261212
bounds: measure $(B)/axisrot-audit
	@$(B)/axisrot-audit $(AUDIT_QUICK) --measure 1 > $(B)/measure/audit.measure
	@cat $(MEASURED:%=$(B)/measure/%.measure) $(B)/measure/audit.measure | awk -f build-aux/bounds.awk > $(B)/bounds.h
	@cmp -s $(B)/bounds.h tests/bounds.h || cp $(B)/bounds.h tests/bounds.h
	@echo "bounds: tests/bounds.h is current"

# docs/testing.md: the text of build-aux/testing.md.in and the measured tables.
testing-doc: measure
	@{ sed '/^@TABLES@$$/,$$d' build-aux/testing.md.in; \
	   awk -f build-aux/testing-doc.awk $(MEASURED:%=$(B)/measure/%.measure); \
	   sed '1,/^@TABLES@$$/d' build-aux/testing.md.in; } > $(B)/testing.md
	@cmp -s $(B)/testing.md docs/testing.md || cp $(B)/testing.md docs/testing.md
	@echo "testing-doc: docs/testing.md is current"

# The benchmark: every function beside the floors and the peers (cglm from
# Debian's libcglm-dev); writes docs/performance.md.  Timings vary from run
# to run: nothing asserts on them.
$(B)/axisrot-bench: bench/bench.c bench/peers.h $(B)/libaxisrot.a
	$(CC) $(WARN) $(CFLAGS) -Isrc -Itests -Ibench bench/bench.c -o $@ $(B)/libaxisrot.a $$(pkg-config --cflags --libs cglm) -lm

bench: $(B)/.deps $(B)/axisrot-bench
	$(B)/axisrot-bench --markdown docs/performance.md
	@echo "bench: wrote docs/performance.md"

# The accuracy audit: every function against MPFR over named domains,
# with the peers; writes docs/accuracy.md and docs/accuracy-*.svg.
AUDIT_SAMPLES ?= 2000
AUDIT_SRC = audit/audit.c audit/subjects.c tests/reference.c
$(B)/axisrot-audit: $(AUDIT_SRC) audit/subjects.h bench/peers.h tests/reference.h tests/ulp.h $(B)/libaxisrot.a
	$(CC) $(WARN) $(CFLAGS) -Isrc -Itests -Iaudit -Ibench $(AUDIT_SRC) -o $@ $(B)/libaxisrot.a \
	  $$(pkg-config --cflags --libs mpfr gmp cglm) -lm -lpthread

audit: $(B)/.deps $(B)/.deps-gnuplot $(B)/axisrot-audit
	$(B)/axisrot-audit --samples $(AUDIT_SAMPLES) --markdown docs/accuracy.md
	@for t in double float long-double; do \
	  $(B)/axisrot-audit sweep --type $$t > $(B)/sweep-$$t.tsv && \
	  gnuplot -e "data='$(B)/sweep-$$t.tsv'; out='docs/accuracy-$$t.svg'; type='$$t'" build-aux/accuracy.gp || exit 1; done
	@printf '\n## Error against theta\n\n' >> docs/accuracy.md
	@for t in double float long-double; do printf '![%s](accuracy-%s.svg)\n\n' $$t $$t >> docs/accuracy.md; done
	@echo "audit: wrote docs/accuracy.md and docs/accuracy-*.svg"
$(B)/.deps-gnuplot: build-aux/deps.sh
	@mkdir -p $(B)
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
	cp $(B)/tex/derivation.pdf $@
	@echo "docs: built $@"
$(B)/.deps-tex: build-aux/deps.sh
	@mkdir -p $(B)
	@build-aux/deps.sh texlive-latex-base texlive-latex-recommended
	@touch $@

check: all test $(B)/axisrot-bench $(B)/axisrot-audit
	tests/t-verify.sh $(B)/axisrot-gen $(DATA) gen/published.txt
	tests/t-gen-cli.sh $(B)/axisrot-gen
	tests/t-regen.sh $(B)/axisrot-gen $(B)/libaxisrot.a
	$(B)/axisrot-bench --quick > /dev/null
	tests/t-audit.sh $(B)/axisrot-audit
	$(B)/axisrot-audit $(AUDIT_QUICK) --bounds tests/bounds.h
	@for cmd in "verify $(DATA) gen/published.txt" "c --type long-double $(DATA)" \
	    "c --header-only --only line_matrix,rx --only t_z --type double,long-double $(DATA)" \
	    "derive --format latex $(DATA) gen/published.txt" "expr --matrix line-point --entry 2 --format latex $(DATA)"; do \
	  $(VALGRIND) -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all \
	    $(B)/axisrot-gen $$cmd > /dev/null || exit 1; done
	@echo "check: valgrind found no error or leak in the generator"
	@echo "check: all passed"

check-sanitize:
	$(MAKE) B=build/sanitize CFLAGS="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" \
	  LDFLAGS="-fsanitize=address,undefined" test

# ---- installation
install: $(B)/libaxisrot.a $(B)/libaxisrot.so
	install -d $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(PKGCONFIGDIR)
	install -m 644 src/axisrot.h $(DESTDIR)$(INCLUDEDIR)/axisrot.h
	install -m 644 $(B)/libaxisrot.a $(DESTDIR)$(LIBDIR)/libaxisrot.a
	install -m 755 $(B)/libaxisrot.so $(DESTDIR)$(LIBDIR)/libaxisrot.so.0
	ln -sf libaxisrot.so.0 $(DESTDIR)$(LIBDIR)/libaxisrot.so
	sed -e 's|@PREFIX@|$(PREFIX)|; s|@LIBDIR@|$(LIBDIR)|; s|@INCLUDEDIR@|$(INCLUDEDIR)|' \
	  axisrot.pc.in > $(DESTDIR)$(PKGCONFIGDIR)/axisrot.pc

uninstall:
	rm -f $(DESTDIR)$(INCLUDEDIR)/axisrot.h $(DESTDIR)$(LIBDIR)/libaxisrot.a \
	  $(DESTDIR)$(LIBDIR)/libaxisrot.so $(DESTDIR)$(LIBDIR)/libaxisrot.so.0 \
	  $(DESTDIR)$(PKGCONFIGDIR)/axisrot.pc

clean:
	rm -rf $(B)
