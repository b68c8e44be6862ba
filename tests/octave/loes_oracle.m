% Independent check of `reckon identify loes` (issue 18 item 3) with GNU
% Octave: the higher-order response of each model (`reckon model show`,
% Octave's own freqresp with the exact delay, unwrapped with unwrap()) and
% the MIL-STD-1797A mismatch minimised by fminsearch from 3 starts; the
% mismatch, omega_sp, zeta_sp, T_theta2 and tau_e must agree with reckon's.
% Usage: octave --no-gui -q loes_oracle.m /path/to/reckon
pkg load control;
args = argv();
reckon = args{1};
failures = 0;

function s = ifelse_str(ok)
  if ok, s = "ok"; else s = "MISMATCH"; end
end

function M = cost(p, w, G, P)
  % p = [K, 1/T_theta2, zeta, omega, tau]
  if p(1) <= 0 || p(2) < 0 || p(3) < 0 || p(4) <= 0 || p(5) < 0
    M = 1e12; return;
  end
  s = 1i * w;
  H = p(1) * (s + p(2)) ./ (s .* (s.^2 + 2 * p(3) * p(4) * s + p(4)^2));
  g = 20 * log10(abs(H));
  ph = (atan2(w, p(2)) - atan2(2 * p(3) * p(4) * w, p(4)^2 - w.^2) - w * p(5)) * 180 / pi - 90;
  M = 20 / numel(w) * sum((G - g).^2 + 0.01745 * (P - ph).^2);
end

models = {"f8-dfbw-landing:direct", "f8-dfbw-landing:sas", "f8-dfbw-landing:isas", ...
          "f8-dfbw-formation:direct", "f8-dfbw-formation:sas", "f8-dfbw-formation:isas", "utility-uav"};
for i = 1:numel(models)
  [st, txt] = system([reckon " model show --aircraft " models{i} " --json"]);
  m = jsondecode(txt);
  sys = ss(m.A, m.B, m.C, m.D);
  w = logspace(-1, 1, 20)';
  H = squeeze(freqresp(sys, w)) .* exp(-1i * w * m.delay_s);
  G = 20 * log10(abs(H));
  P = unwrap(angle(H)) * 180 / pi;
  P = P - 360 * round((P(1) + 90) / 360);
  best = Inf;
  for wn0 = [1 3 8]
    for z0 = [0.7]
      for t0 = [0.1]
        p0 = [abs(H(10)) * w(10), 1, z0, wn0, t0];
        [p, M] = fminsearch(@(p) cost(p, w, G, P), p0, optimset("MaxFunEvals", 6000, "MaxIter", 6000, "TolX", 1e-10, "TolFun", 1e-13, "Display", "off"));
        if M < best, best = M; bp = p; end
      end
    end
  end
  [st, txt] = system([reckon " identify loes --aircraft " models{i} " --json"]);
  r = jsondecode(txt);
  d = [abs(r.mismatch - best) / max(best, 1), abs(r.omega_sp_rad_s - bp(4)) / bp(4), abs(r.zeta_sp - bp(3)), ...
       abs(r.T_theta2_s - 1 / bp(2)) / (1 / bp(2)), abs(r.tau_e_s - bp(5))];
  ok = all(d < [1e-4, 1e-3, 1e-3, 1e-3, 1e-4]);
  printf("%-26s octave M %.4f w %.4f z %.4f T2 %.4f tau %.4f | reckon M %.4f w %.4f z %.4f T2 %.4f tau %.4f %s\n", ...
         models{i}, best, bp(4), bp(3), 1 / bp(2), bp(5), r.mismatch, r.omega_sp_rad_s, r.zeta_sp, r.T_theta2_s, ...
         r.tau_e_s, ifelse_str(ok));
  failures += !ok;
end
printf("loes_oracle: %d failure(s)\n", failures);
exit(failures > 0);
