% Independent check of `reckon hq bandwidth` against GNU Octave: omega_180,
% omega_BW_phase, omega_BW_gain, omega_BW, tau_p (eq. 2.14) and the CHR
% regressions (eq. 2.15/2.16) computed here on the exact-delay frequency
% response of generated models (seeded), crossings refined with fzero, to
% 1e-6 relative. Usage: octave --no-gui -q hq_oracle.m /path/to/reckon WORKDIR
pkg load control;
addpath(fileparts(mfilename("fullpath")));  % mat2json.m, write_model.m
args = argv();
reckon = args{1};
work = args{2};
if !exist(work, "dir") mkdir(work); end
rand("seed", 31415); randn("seed", 31415);
failures = 0; checks = 0;


% G(jw) with the exact delay, Octave's own frequency response of ss().
function g = resp(sys, tau, w)
  g = squeeze(freqresp(sys, w(:)));
  g = g(:) .* exp(-1i * w(:) * tau);
end

% Bandwidth quantities from a dense grid, unwrapped with unwrap(), each
% crossing refined with fzero on the phase continued from its grid point.
function q = octave_bandwidth(sys, tau)
  w = logspace(-3, 3, 12001)';
  g = resp(sys, tau, w);
  ph = unwrap(angle(g)) * 180 / pi;
  mag = 20 * log10(abs(g));
  cont = @(k, x) ph(k) + angle(resp(sys, tau, x) / g(k)) * 180 / pi;
  q = struct("w180", NaN, "wp", NaN, "wg", NaN, "wbw", NaN, "taup", NaN);
  k180 = find(ph(1:end-1) > -180 & ph(2:end) <= -180, 1);
  wlimit = w(end);
  if !isempty(k180)
    q.w180 = fzero(@(x) cont(k180, x) + 180, [w(k180), w(k180 + 1)], optimset("TolX", 1e-15));
    wlimit = q.w180;
    k2 = find(w <= 2 * q.w180, 1, "last");
    q.taup = -(cont(k2, 2 * q.w180) + 180) / (180 / pi * 2 * q.w180);
    target = 20 * log10(abs(resp(sys, tau, q.w180))) + 6;
    below = find(w < q.w180);
    kg = find(mag(below(1:end-1)) >= target & mag(below(2:end)) < target, 1, "last");
    if !isempty(kg)
      hi = min(w(kg + 1), q.w180);
      q.wg = fzero(@(x) 20 * log10(abs(resp(sys, tau, x))) - target, [w(kg), hi], optimset("TolX", 1e-15));
    end
  end
  below = find(w < wlimit);
  kp = find(ph(below(1:end-1)) >= -135 & ph(below(2:end)) < -135, 1, "last");
  if !isempty(kp)
    q.wp = fzero(@(x) cont(kp, x) + 135, [w(kp), w(kp + 1)], optimset("TolX", 1e-15));
  end
  q.wbw = min([q.wp, q.wg]);
end

function v = field_or_nan(p, name)
  v = p.(name);
  if isempty(v) v = NaN; end
end

function [failures, checks] = expect_rel(failures, checks, what, got, want, rtol)
  checks += 1;
  if isnan(want) || isnan(got)
    if !(isnan(want) && isnan(got))
      printf("FAIL %s: reckon %g, octave %g (one is undefined)\n", what, got, want);
      failures += 1;
    end
    return;
  end
  if abs(got - want) > rtol * max(abs(want), 1e-12)
    printf("FAIL %s: reckon %.12g, octave %.12g (rel %.3g)\n", what, got, want, abs(got - want) / abs(want));
    failures += 1;
  end
end

% Models: stable random n = 2..5, rate-like (an integrator appended: theta
% from q) and attitude-like (no free s); the output sign is set so the
% low-frequency gain is positive (the pilot's sign of Aircraft::pilot_model).
delays = [0, 0.05, 0.1, 0.2, 0.35];
for n = 2:5
  for variant = 1:4
    A = randn(n); A = A - (max(real(eig(A))) + 0.3 + rand()) * eye(n);
    B = randn(n, 1); C = randn(1, n); D = 0;
    if mod(variant, 2) == 1   % append the integrator theta' = y
      A = [A, zeros(n, 1); C, 0]; B = [B; 0]; C = [zeros(1, n), 1];
      sys0 = ss(A, B, C, D);
      lowgain = real(squeeze(freqresp(sys0, 1e-6)) * 1i * 1e-6);
    else
      sys0 = ss(A, B, C, D);
      lowgain = real(squeeze(freqresp(sys0, 1e-6)));
    end
    if lowgain < 0 C = -C; end
    model_delay = 0.05 * (variant > 2);
    sys = ss(A, B, C, D);
    file = fullfile(work, sprintf("hq_model_%d_%d.json", n, variant));
    write_model(file, "hq_oracle", A, B, C, D, model_delay);
    [status, out] = system(sprintf("%s hq bandwidth --model %s --delays 0:0.35:0.05 --json", reckon, file));
    if status != 0
      printf("FAIL reckon exit %d for %s: %s\n", status, file, out); failures += 1; continue;
    end
    doc = jsondecode(out);
    for k = 1:numel(doc.points)
      p = doc.points(k);
      if iscell(doc.points) p = doc.points{k}; end
      tau = model_delay + p.delay_s;
      q = octave_bandwidth(sys, tau);
      tag = sprintf("n=%d v=%d delay=%.2f", n, variant, p.delay_s);
      [failures, checks] = expect_rel(failures, checks, [tag " total_delay_s"], p.total_delay_s, tau, 1e-12);
      [failures, checks] = expect_rel(failures, checks, [tag " omega_180"], field_or_nan(p, "omega_180_rad_s"), q.w180, 1e-6);
      [failures, checks] = expect_rel(failures, checks, [tag " omega_bw_phase"], field_or_nan(p, "omega_bw_phase_rad_s"), q.wp, 1e-6);
      [failures, checks] = expect_rel(failures, checks, [tag " omega_bw_gain"], field_or_nan(p, "omega_bw_gain_rad_s"), q.wg, 1e-6);
      [failures, checks] = expect_rel(failures, checks, [tag " omega_bw"], field_or_nan(p, "omega_bw_rad_s"), q.wbw, 1e-6);
      [failures, checks] = expect_rel(failures, checks, [tag " tau_p"], field_or_nan(p, "tau_p_s"), q.taup, 1e-6);
      if !isnan(q.taup) && !isnan(q.wbw)
        [failures, checks] = expect_rel(failures, checks, [tag " chr_fixed_base"], p.chr_fixed_base, 3.47 - 0.48 * q.wbw + 7.2 * q.taup, 1e-6);
        [failures, checks] = expect_rel(failures, checks, [tag " chr_inflight"], p.chr_inflight, 3.8 - 0.27 * q.wbw + 5.7 * q.taup, 1e-6);
      end
    end
  end
end

printf("hq_oracle: %d checks, %d failures\n", checks, failures);
exit(failures > 0);
