% Independent check of reckon's linear algebra against GNU Octave's control
% package: reckon predictor, lti c2d, lti kalman, freq and lti step on models
% generated here (seeded), compared to 1e-6 relative (1e-4 s for the
% effective delay). Usage: octave --no-gui -q oracle.m /path/to/reckon WORKDIR
pkg load control;
addpath(fileparts(mfilename("fullpath")));  % mat2json.m, write_model.m
args = argv();
reckon = args{1};
work = args{2};
if !exist(work, "dir") mkdir(work); end
rand("seed", 20001); randn("seed", 20001);
failures = 0; checks = 0;


function doc = run_reckon(cmd)
  [status, out] = system(cmd);
  if status != 0
    error("reckon failed (%d): %s\n%s", status, cmd, out);
  end
  doc = jsondecode(out);
end

function [failures, checks] = expect_close(failures, checks, what, got, want, rtol)
  checks += 1;
  got = double(got); want = double(want);
  if !isequal(size(got), size(want)) && numel(got) == numel(want)
    got = reshape(got, size(want));
  end
  if !isequal(size(got), size(want))
    printf("FAIL %s: size %s vs %s\n", what, mat2str(size(got)), mat2str(size(want)));
    failures += 1; return;
  end
  err = max(abs(got(:) - want(:)));
  scale = max(abs(want(:)));
  if err > rtol * max(scale, 1e-12) + 1e-14
    printf("FAIL %s: max error %.3g (scale %.3g)\n", what, err, scale);
    failures += 1;
  end
end

% Models: random n = 2..6, some with a zero eigenvalue (the theta state), some
% unstable; plus a pitch-attitude model like the thesis's 3-state one.
models = {};
for n = 2:6
  for variant = 1:3
    A = randn(n) * 2;
    if variant == 2
      A(:, end) = 0;            % zero eigenvalue, A singular
    elseif variant == 3
      A = A - (max(real(eig(A))) + 0.5) * eye(n);  % stable
    end
    m = 1 + (n > 4);
    models{end+1} = struct("A", A, "B", randn(n, m), "C", randn(1 + (n > 3), n), "D", zeros(1 + (n > 3), m), ...
                           "delay", 0.05 * variant);
  end
end
Asp = [-3.1 1 0; -12.4 -4.2 0; 0 1 0];
models{end+1} = struct("A", Asp, "B", [-0.3; -20.5; 0], "C", [0 0 1], "D", 0, "delay", 0.183);

for k = 1:numel(models)
  M = models{k};
  path = fullfile(work, sprintf("model_%02d.json", k));
  write_model(path, "oracle", M.A, M.B, M.C, M.D, M.delay);
  sys = ss(M.A, M.B, M.C, M.D);
  extra = 0.1 * mod(k, 3);
  tau = M.delay + extra;

  % predictor: phi = e^{A tau}, gamma = int_0^tau e^{As} ds B (c2d's Bd).
  doc = run_reckon(sprintf("%s predictor --model %s --delay %.17g --json", reckon, path, extra));
  sd = c2d(sys, tau, "zoh");
  [failures, checks] = expect_close(failures, checks, sprintf("predictor phi model %d", k), doc.phi, expm(M.A * tau), 1e-6);
  [failures, checks] = expect_close(failures, checks, sprintf("predictor gamma model %d", k), doc.gamma, sd.b, 1e-6);
  [failures, checks] = expect_close(failures, checks, sprintf("predictor total_delay_s model %d", k), doc.total_delay_s, tau, 1e-12);

  % c2d at 30 and 130 Hz.
  for rate = [30 130]
    doc = run_reckon(sprintf("%s lti c2d --model %s --rate %g --json", reckon, path, rate));
    sd = c2d(sys, 1 / rate, "zoh");
    [failures, checks] = expect_close(failures, checks, sprintf("c2d Ad model %d %g Hz", k, rate), doc.Ad, sd.a, 1e-6);
    [failures, checks] = expect_close(failures, checks, sprintf("c2d Bd model %d %g Hz", k, rate), doc.Bd, sd.b, 1e-6);
    [failures, checks] = expect_close(failures, checks, sprintf("c2d Cd model %d", k), doc.Cd, sd.c, 1e-12);
  end

  % freq: magnitude and phase with the exact delay (phase compared modulo
  % 360 here; continuity is checked below).
  w = logspace(-2, 2, 37);
  wtext = strjoin(arrayfun(@(x) sprintf("%.17g", x), w, "UniformOutput", false), ",");
  doc = run_reckon(sprintf("%s freq --model %s --delay %.17g --w %s --json", reckon, path, extra, wtext));
  H = squeeze(freqresp(sys(1, 1), w)).' .* exp(-1i * w * tau);
  [failures, checks] = expect_close(failures, checks, sprintf("freq mag_db model %d", k), doc.mag_db(:).', 20 * log10(abs(H)), 1e-6);
  dphase = mod(doc.phase_deg(:).' - angle(H) * 180 / pi + 180, 360) - 180;
  checks += 1;
  if max(abs(dphase)) > 1e-6 * max(1, max(abs(doc.phase_deg)))
    printf("FAIL freq phase model %d: max error %.3g deg\n", k, max(abs(dphase))); failures += 1;
  end
  % Continuity: the rational part's phase never jumps by more than 90 deg
  % between these closely spaced points unless a lightly damped mode sits there.
  rational = doc.phase_deg(:).' + w * tau * 180 / pi;
  checks += 1;
  if any(abs(diff(rational)) > 180)
    printf("FAIL freq phase continuity model %d\n", k); failures += 1;
  end

  % kalman on the stable models: measure all states, and theta (last state).
  if all(real(eig(M.A)) < 0) || k == numel(models)
    n = rows(M.A);
    r = 0.01 + rand(1, n);
    rtext = strjoin(arrayfun(@(x) sprintf("%.17g", x), r, "UniformOutput", false), ",");
    doc = run_reckon(sprintf("%s lti kalman --model %s --measure all --q 0.5 --r %s --json", reckon, path, rtext));
    [L, P] = lqe(M.A, M.B, eye(n), 0.5 * eye(columns(M.B)), diag(r));
    [failures, checks] = expect_close(failures, checks, sprintf("kalman L all model %d", k), doc.L, L, 1e-6);
    [failures, checks] = expect_close(failures, checks, sprintf("kalman P all model %d", k), doc.P, P, 1e-6);
    Ct = zeros(1, n); Ct(end) = 1;
    if rank(obsv(M.A, Ct)) == n
      doc = run_reckon(sprintf("%s lti kalman --model %s --measure theta --q 0.01 --r 0.033333 --json", reckon, path));
      [L, P] = lqe(M.A, M.B, Ct, 0.01 * eye(columns(M.B)), 0.033333);
      [failures, checks] = expect_close(failures, checks, sprintf("kalman L theta model %d", k), doc.L, L, 1e-6);
      [failures, checks] = expect_close(failures, checks, sprintf("kalman P theta model %d", k), doc.P, P, 1e-6);
    end
  end
end

% step and effective delay on models with a well-defined steepest tangent.
steps = {struct("A", [-1 1; 0 -1.5], "B", [0; 1], "C", [1 0], "delay", 0), ...
         struct("A", [-2 1; -9 -1.5], "B", [0; 9], "C", [1 0], "delay", 0.1), ...
         struct("A", Asp, "B", [0.3; 20.5; 0], "C", [0 0 1], "delay", 0.183), ...
         struct("A", [-5 0 0; 1 -2 0; 0 1 -0.7], "B", [5; 0; 0], "C", [0 0 0.7], "delay", 0.05)};
for k = 1:numel(steps)
  S = steps{k};
  path = fullfile(work, sprintf("step_%02d.json", k));
  write_model(path, "oracle", S.A, S.B, S.C, 0, S.delay);
  sys = ss(S.A, S.B, S.C, 0);
  extra = 0.05;
  tau = S.delay + extra;
  t = 0:0.05:3;
  ttext = strjoin(arrayfun(@(x) sprintf("%.17g", x), t, "UniformOutput", false), ",");
  doc = run_reckon(sprintf("%s lti step --model %s --delay %.17g --t %s --json", reckon, path, extra, ttext));
  want = zeros(size(t));
  for i = 1:numel(t)
    te = t(i) - tau;
    if te > 0
      sd = c2d(sys, te, "zoh");
      want(i) = S.C * sd.b;
    end
  end
  [failures, checks] = expect_close(failures, checks, sprintf("step y model %d", k), doc.y(:).', want, 1e-6);
  % Effective delay: steepest tangent of the step response on a fine grid
  % (impulse = slope), to the intercept with the initial value 0.
  slowest = min(abs(eig(S.A)(abs(eig(S.A)) > 1e-9)));
  T = 40 / slowest;
  % Vectorised modal form (the models have distinct eigenvalues):
  % y'(t) = sum c_i b_i e^{l_i t}, y(t) = sum c_i b_i (e^{l_i t} - 1)/l_i.
  tf = linspace(0, T, 2000001);
  [V, L] = eig(S.A); l = diag(L);
  cb = ((S.C * V).' .* (V \ S.B));
  E = exp(l * tf);
  ydot = real(cb.' * E);
  G = zeros(size(E));
  for j = 1:numel(l)
    if abs(l(j)) < 1e-12
      G(j, :) = tf;
    else
      G(j, :) = (E(j, :) - 1) / l(j);
    end
  end
  y = real(cb.' * G);
  [~, i] = max(abs(ydot));
  teff = tf(i) - y(i) / ydot(i) + tau;
  checks += 1;
  if abs(doc.effective_delay_s - teff) > 1e-4
    printf("FAIL effective delay model %d: reckon %.6f octave %.6f\n", k, doc.effective_delay_s, teff);
    failures += 1;
  end
end

printf("octave oracle: %d checks, %d failures\n", checks, failures);
exit(failures > 0);
