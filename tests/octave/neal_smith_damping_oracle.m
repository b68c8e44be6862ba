% Independent check of the Neal-Smith closed-loop damping (`closed_loop_damping`
% of `reckon hq neal-smith --json`) in GNU Octave: for every catalogue
% aircraft at several added delays, the pilot reckon found (gain, lead, lag,
% the MIL-STD integrator) closes the loop on the model `reckon model show`
% (the F-8's other flight-control modes too)
% prints; Octave finds the closed-loop pole nearest j omega_res from the
% roots of the loop with the delay as an order-14 Pade approximant
% (padecoef), refined by Newton's method on the exact 1 + L(s) (expm-free:
% C (sI - A)^-1 B e^{-tau s}), and compares -Re(s)/|s| to 1e-10.
% Usage: octave --no-gui -q neal_smith_damping_oracle.m /path/to/reckon
pkg load control;
args = argv();
reckon = args{1};
failures = 0; checks = 0;

function out = run_json(cmd)
  [status, text] = system(cmd);
  if status != 0
    error("'%s' failed (%d): %s", cmd, status, text);
  end
  out = jsondecode(text);
end

[~, names] = system([reckon " model list"]);
names = regexp(strtrim(names), "^(\\S+)", "tokens", "lineanchors");
names = [cellfun(@(c) c{1}, names, "UniformOutput", false), ...
         {"f8-dfbw-formation:direct", "f8-dfbw-formation:isas", "f8-dfbw-landing:direct", "f8-dfbw-landing:isas"}];
for i = 1:numel(names)
  name = names{i};
  m = run_json(sprintf("%s model show --aircraft %s --json", reckon, name));
  A = m.A; B = m.B; C = reshape(m.C, 1, []); D = m.D;
  if isvector(A) && numel(A) > 1, A = reshape(A, sqrt(numel(A)), []); end
  for added = [0, 0.05, 0.1]
    r = run_json(sprintf("%s hq neal-smith --aircraft %s --delay %g --json", reckon, name, added));
    p = r.points(1);
    if isempty(p.closed_loop_damping)
      continue;  % no pilot (the criterion's own verdict), nothing to compare
    end
    tau = m.delay_s + added + p.pilot_delay_s;
    K = p.pilot_gain; t1 = p.lead_s; t2 = p.lag_s;
    integ = p.integrator_added;
    [pn, pd] = tfdata(tf(ss(A, B, C, D)), "v");
    [dn, dd] = padecoef(tau, 14);
    numL = K * conv(conv(pn, dn), [t1 1]);
    denL = conv(conv(pd, dd), [t2 1]);
    if integ
      numL = conv(numL, [5 1]); denL = conv(denL, [1 0]);
    end
    n = max(numel(numL), numel(denL));
    numL = [zeros(1, n - numel(numL)) numL]; denL = [zeros(1, n - numel(denL)) denL];
    rts = roots(denL + numL);
    rts = rts(imag(rts) > 1e-9);
    [~, k] = min(abs(rts - 1i * p.resonance_rad_s));
    s = rts(k);
    f = @(s) 1 + K * (t1 * s + 1) / (t2 * s + 1) * (integ * (5 * s + 1) / s + !integ) * exp(-tau * s) * ...
             (C * ((s * eye(rows(A)) - A) \ B) + D);
    for it = 1:60
      h = 1e-7 * max(1, abs(s));
      step = f(s) / ((f(s + h) - f(s - h)) / (2 * h));
      s -= step;
      if abs(step) <= 1e-13 * abs(s), break; end
    end
    zeta = -real(s) / abs(s);
    checks += 1;
    if abs(p.closed_loop_damping - zeta) > 1e-10
      printf("FAIL %s +%g s: reckon zeta %.12g, octave %.12g (|1+L| = %g)\n", name, added, p.closed_loop_damping, ...
             zeta, abs(f(s)));
      failures += 1;
    end
  end
end
printf("neal_smith_damping_oracle: %d checks, %d failures\n", checks, failures);
if checks < 20
  printf("FAIL too few checks (%d): the criterion graded fewer loops than expected\n", checks);
  failures += 1;
end
exit(failures > 0);
