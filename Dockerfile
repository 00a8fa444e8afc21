# The CommonRoad competition image: scenarios mounted at /commonroad/scenarios, solutions written
# to /commonroad/solutions, summary and logs to /commonroad/logs when mounted. Build and test:
# tools/container.sh build|run|test.

# Build stage: the Debian build dependencies, a Release build, the unit tests, the .deb. The
# corpus is not in the image, so the tests that need it skip, naming it; the function-size lint
# (clang-tidy, a minute) is the host CI's.
FROM debian:bookworm-slim AS build
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
COPY tools/setup_deps.sh tools/setup_deps.sh
RUN FRENETIX_NO_PYTHON=1 tools/setup_deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake --preset release -DFRENETIX_WITH_PYTHON=OFF \
 && cmake --build --preset release -j "$(nproc)" \
 && ctest --preset release -j "$(nproc)" -E "CorpusRegression|Lint" --output-on-failure \
 && cd build && cpack -G DEB

# The competition image plans from the command line: no Python module (python3-crfrenet) in it.

# Runtime stage: the .deb and its runtime packages (SUMO for interactive scenarios), no
# compilers, no -dev packages.
FROM debian:bookworm-slim
ENV DEBIAN_FRONTEND=noninteractive
COPY --from=build /src/build/frenetix_0.1.0_amd64.deb /tmp/
RUN apt-get update \
 && apt-get install -y --no-install-recommends /tmp/frenetix_0.1.0_amd64.deb \
 && rm -rf /var/lib/apt/lists/* /tmp/frenetix_0.1.0_amd64.deb
COPY tools/container/entrypoint.sh /usr/local/bin/frenetix-competition
ENV FRENETIX_BUDGET=6h FRENETIX_JOBS=2
ENTRYPOINT ["/usr/local/bin/frenetix-competition"]
