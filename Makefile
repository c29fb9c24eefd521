# TC-SatMVS for QGIS — the two commands of the README: `make demo` and `make test`.
SHELL := /bin/bash
.DEFAULT_GOAL := help

VENV        := .venv
PY          := $(VENV)/bin/python
BENCH_VENV  := .bench-venv
QGIS_PROCESS := /usr/bin/qgis_process.bin
DEB_PACKAGES := qgis python3-qgis qgis-providers gdal-bin python3-gdal python3-pyproj python3-scipy python3-matplotlib python3-venv xvfb xauth
BENCH_DEB    := libtiff-dev pkg-config
PROFILE_DIR ?= $(HOME)/.local/share/QGIS/QGIS3/profiles/default
SUDO        := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

export QT_QPA_PLATFORM := offscreen
export XDG_RUNTIME_DIR ?= /tmp/runtime-$(shell id -un)

BANDIT_VENV := .bandit-venv

.PHONY: help setup debian-packages install lint test demo bench bench-peer bench-gsd package translations clean

help:
	@echo "make demo   set up, then run the RPC tools through qgis_process on a generated image"
	@echo "make test   set up, then lint (ruff) and run the whole test suite"
	@echo "make package   dist/tcsatmvs-<version>.zip for the QGIS plugin repository (Bandit-scanned)"
	@echo "make setup | install | bench | bench-peer | bench-gsd | translations | clean"

# Installs only what is missing, so it is cheap to run again (idempotent).
debian-packages:
	@missing=""; for p in $(DEB_PACKAGES) $(EXTRA_DEB); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

$(VENV)/.installed: requirements.txt requirements-dev.txt | debian-packages
	@test -x $(PY) || /usr/bin/python3 -m venv --system-site-packages $(VENV)
	@# keep Debian's numpy: GDAL's bindings are built against it
	@/usr/bin/python3 -c "import numpy; print('numpy==' + numpy.__version__)" > $(VENV)/constraints.txt
	$(PY) -m pip install -q --disable-pip-version-check -r requirements.txt -r requirements-dev.txt \
	  -c $(VENV)/constraints.txt
	@touch $@

setup: debian-packages $(VENV)/.installed
	@mkdir -p $(XDG_RUNTIME_DIR) && chmod 700 $(XDG_RUNTIME_DIR)

lint: setup
	$(VENV)/bin/ruff check .

# Link this checkout into the default QGIS profile as plugin `tcsatmvs`, and enable it.
install: setup
	@dest="$(PROFILE_DIR)/python/plugins/tcsatmvs"; mkdir -p "$$(dirname "$$dest")"; \
	if [ -e "$$dest" ] && [ ! -L "$$dest" ]; then \
	  echo "error: $$dest exists and is not a link; move it away first"; exit 1; fi; \
	ln -sfn "$(CURDIR)" "$$dest"; echo "linked $$dest -> $(CURDIR)"
	@out=$$($(QGIS_PROCESS) plugins enable tcsatmvs 2>&1) || echo "$$out" | grep -q "already enabled" \
	  || { echo "$$out"; exit 1; }
	@echo "enabled plugin tcsatmvs in $(PROFILE_DIR)"

# Bandit (the plugin repository's upload scan) in a throwaway venv of its own
$(BANDIT_VENV)/.installed:
	@test -x $(BANDIT_VENV)/bin/python || /usr/bin/python3 -m venv $(BANDIT_VENV)
	$(BANDIT_VENV)/bin/pip install -q --disable-pip-version-check bandit==1.9.4
	@touch $@

test: setup $(BANDIT_VENV)/.installed
	$(VENV)/bin/ruff check .
	$(PY) -m pytest -q tests

# pylupdate5 (pyqt5-dev-tools) extracts, lrelease (qttools5-dev-tools) compiles i18n/*.ts
translations:
	@$(MAKE) --no-print-directory debian-packages EXTRA_DEB="pyqt5-dev-tools qttools5-dev-tools"
	/usr/bin/python3 scripts/translations.py

package: setup translations $(BANDIT_VENV)/.installed
	@zip=$$($(PY) scripts/package.py) && echo "built $$zip" && rm -rf build/package && mkdir -p build/package \
	  && cd build/package && unzip -q "$$zip" && $(CURDIR)/$(BANDIT_VENV)/bin/bandit -r -q -ll tcsatmvs \
	  && echo "bandit: no medium or high finding"

demo: install
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(PY) scripts/demo.py --qgis-process $(QGIS_PROCESS) --out demo_output

$(BENCH_VENV)/.installed: benchmarks/requirements.txt
	@$(MAKE) --no-print-directory debian-packages EXTRA_DEB="$(BENCH_DEB)"
	@test -x $(BENCH_VENV)/bin/python || /usr/bin/python3 -m venv $(BENCH_VENV)
	$(BENCH_VENV)/bin/pip install -q --disable-pip-version-check -r benchmarks/requirements.txt
	@touch $@

bench: setup $(BENCH_VENV)/.installed
	$(BENCH_VENV)/bin/python benchmarks/bench_rpc.py

clean:
	rm -rf demo_output .pytest_cache build dist
	find . -name __pycache__ -prune -exec rm -rf {} +

# The peer (CARS, CNES) in its own venv; see benchmarks/bench_peer.py
.cars-venv/.installed:
	@test -x .cars-venv/bin/python || /usr/bin/python3 -m venv .cars-venv
	.cars-venv/bin/pip install -q --disable-pip-version-check cars==1.3.0
	@touch $@

# The second peer (s2p, CMLA) in its own venv; its matchers compile against Debian's headers.
# pyproj is held below 3.7: s2p 1.0b25 still calls pyproj.transform.
S2P_DEB := libtiff-dev libpng-dev libjpeg-dev libfftw3-dev libgdal-dev libgeotiff-dev
.s2p-venv/.installed:
	@$(MAKE) --no-print-directory debian-packages EXTRA_DEB="$(S2P_DEB)"
	@test -x .s2p-venv/bin/python || /usr/bin/python3 -m venv .s2p-venv
	.s2p-venv/bin/pip install -q --disable-pip-version-check numpy scipy rasterio utm "pyproj<3.7" \
	  beautifulsoup4 lxml plyfile "plyflatten>=0.2.0" ransac "rpcm>=1.4.6" "srtm4>=1.1.2" requests
	.s2p-venv/bin/pip install -q --disable-pip-version-check --no-deps --no-build-isolation s2p==1.0b25
	@touch $@

bench-peer: setup .cars-venv/.installed .s2p-venv/.installed
	$(PY) benchmarks/bench_peer.py
	$(PY) benchmarks/bench_synthetic_peers.py

# Our matchers' own noise at 0.5, 1 and 2 m (three-cornered hat with CARS and s2p)
bench-gsd: setup .cars-venv/.installed .s2p-venv/.installed
	$(PY) benchmarks/bench_real_gsd.py
