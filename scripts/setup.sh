#!/usr/bin/env bash
# Installs every Debian package reckon needs. Idempotent: when everything is
# present it only runs dpkg-query and returns within a second or two.
set -euo pipefail

PACKAGES=(
  build-essential cmake g++ gfortran pkg-config python3
  libeigen3-dev libslicot-dev liblapack-dev libblas-dev
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libfmt-dev
  libnlopt-cxx-dev libboost-math-dev libsqlite3-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  octave octave-control
  clang libclang-rt-14-dev
  # The station (docs/station.md): SDL2 window and stick, Dear ImGui with its
  # SDL2/OpenGL3 backends, Mesa's software OpenGL, stb's PNG writer, and an
  # X server without a screen for the rendering tests (.ci/run starts it).
  libsdl2-dev libimgui-dev libstb-dev libgl-dev libgl1-mesa-dri xvfb xauth fonts-dejavu-core
  # xdotool types real X key events into the windows in the rating-dialog test.
  xdotool
  # The session database export (src/record): MATLAB .mat files.
  libmatio-dev
  # Identification (src/identify): Ceres Solver's Levenberg-Marquardt.
  libceres-dev
  # The station's out-front video (GStreamer through appsink): the headers,
  # and base (videotestsrc, videoconvert, appsink, uridecodebin) and good
  # (udpsrc/udpsink, the RTP payloaders) for the loopback test; libav
  # (avdec_h264) decodes a vehicle's H.264, ugly (x264enc) sends it in the test.
  # tools (gst-launch-1.0) plays the camera in the station's end-to-end test.
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  gstreamer1.0-libav gstreamer1.0-plugins-ugly gstreamer1.0-tools
  # Slurm (examples/slurm, docs/slurm.md): the controller, the node daemon and
  # the client commands, and munge for their authentication; the slurm_array
  # test starts a one-node cluster of its own with them (the packages' own
  # services are not used: nothing is enabled or configured here).
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# gnuplot: any flavour will do (gnuplot-nox on servers, gnuplot-qt on desktops).
command -v gnuplot >/dev/null 2>&1 || missing+=(gnuplot-nox)
# Chromium: the study report's test loads report.html in it, headless.
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
# Node.js and npm (for the independent MAVLink check): the base image ships
# them as one package; Debian's own split packages are the fallback.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PACKAGES[@]} packages present"
fi
