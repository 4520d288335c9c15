%% Lesson 6: resonance -- m y'' + c y' + k y = F cos(w t)
% A spring-mass-damper pushed by a periodic force (a car hitting a row of
% bumps, say). Starting from rest, y(0) = 0 and y'(0) = 0. The natural
% frequency is w0 = sqrt(k/m). What happens when the forcing frequency w
% approaches w0?

%% The undamped closed form
% With c = 0 try the particular solution A cos(w t): (k - m w^2) A = F,
% so A = F/(k - m w^2). Add the free motion B cos(w0 t) and fit y(0) = 0
% (B = -A; y'(0) = 0 holds already):
%     y(t) = F/(k - m w^2) (cos(w t) - cos(w0 t)),   w ~= w0.
syms y(t) w
syms m k F positive
Dy = diff(y, t);
yw = dsolve(m*diff(y, t, 2) + k*y == F*cos(w*t), [y(0) == 0, Dy(0) == 0])
assert(isAlways(simplify(yw - F/(k - m*w^2)*(cos(w*t) - cos(sqrt(k/m)*t))) == 0), 'undamped closed form');

%% The resonant limit w -> w0
% Numerator and denominator both vanish at w = w0; by l'Hopital's rule in w,
%     d/dw (cos(w t) - cos(w0 t)) = -t sin(w t),   d/dw (k - m w^2) = -2 m w,
% so y -> F t sin(w0 t)/(2 m w0) = F/(2 sqrt(k m)) t sin(sqrt(k/m) t).
Y = limit(yw, w, sqrt(k/m))
Yhand = F/(2*sqrt(k*m))*t*sin(sqrt(k/m)*t);
assert(isAlways(simplify(Y - Yhand) == 0), 'resonant limit F/(2 sqrt(km)) t sin(sqrt(k/m) t)');
% It is also what dsolve gives when the forcing is exactly at w0: the
% amplitude grows linearly in time, without bound. (With k, m > 0,
% dsolve sees that sqrt(k/m) is the root sqrt(k)/sqrt(m) of m r^2 + k.)
Yres = dsolve(m*diff(y, t, 2) + k*y == F*cos(sqrt(k/m)*t), [y(0) == 0, Dy(0) == 0]);
assert(isAlways(simplify(Yres - Yhand) == 0), 'dsolve at resonance');

%% The course's experiments: m = 1, k = 1, F = 1, w = 1, c = 0, 0.1, 1
% The course's ypms.m is the first-order system y1' = y2,
% y2' = (F cos(w t) - c y2 - k y1)/m, solved with ode45. Here each case is
% also solved in closed form (legacy dsolve strings) and the two compared.
% For c > 0 the transient dies away and the steady amplitude is
%     F/sqrt((k - m w^2)^2 + (c w)^2) = 1/c at w = 1:  10 for c = 0.1, 1 for c = 1.
cs = [0 0.1 1];
ysol = {dsolve('D2y + y = cos(t)', 'y(0) = 0', 'Dy(0) = 0'), ...
        dsolve('D2y + 0.1*Dy + y = cos(t)', 'y(0) = 0', 'Dy(0) = 0'), ...
        dsolve('D2y + Dy + y = cos(t)', 'y(0) = 0', 'Dy(0) = 0')};
assert(isAlways(simplify(ysol{1} - t*sin(t)/2) == 0), 'c = 0: y = t sin(t)/2');
tend = 150;
opts = odeset('RelTol', 1e-8, 'AbsTol', 1e-10);
ampl = zeros(1, 3);
figure
for j = 1:3
  c = cs(j);
  [tn, yn] = ode45(@(t, y) [y(2); cos(t) - c*y(2) - y(1)], [0 tend], [0; 0], opts);
  yf = matlabFunction(ysol{j});
  yc = yf(tn');
  assert(max(abs(yn(:, 1)' - yc)) < 1e-5*max(1, max(abs(yc))), sprintf('ode45 vs dsolve, c = %g', c));
  late = tn > tend - 2*pi;
  ampl(j) = max(abs(yn(late, 1)));
  subplot(3, 1, j)
  plot(tn, yn(:, 1), 'b-')
  grid on
  xlabel('Time t (s)')
  ylabel('Displacement y (m)')
  title(sprintf('m = 1, c = %g, k = 1, \\omega = 1', c))
  if j == 1
    hold on
    plot(tn, tn/2, 'r--', tn, -tn/2, 'r--')
    hold off
    legend('y(t)', 'envelope \pm t/2')
  end
end
fprintf('late amplitude: c = 0: %.2f (envelope t/2 = %.1f), c = 0.1: %.4f, c = 1: %.4f\n', ...
        ampl(1), tend/2, ampl(2), ampl(3));
% For c = 0 the last peak of |t sin t|/2 lies within pi of tend.
assert(ampl(1) <= tend/2 && ampl(1) >= (tend - pi)/2, 'undamped resonance grows like t/2');
% (For c = 0.1 the transient, about 10 e^(-t/20), is still 0.006 at t = 150.)
assert(abs(ampl(2) - 10) < 0.02 && abs(ampl(3) - 1) < 1e-3, 'steady amplitudes 1/c');

%% Near resonance without damping: beats
% With c = 0 and w = 0.9, 1.1, 1.2 the closed form above rewrites (sum to
% product) as
%     y = 2 F/(k - m w^2) sin((w0 - w) t/2) sin((w0 + w) t/2):
% a fast oscillation inside the slow envelope +-2 |sin((w0 - w) t/2)|/|1 - w^2|.
% The peak is 2/|1 - w^2|: 10.53, 9.52, 4.55, and the envelope repeats
% every 2 pi/|1 - w| s -- closer to w0 means bigger and slower beats.
ws = [0.9 1.1 1.2];
tb = 0:0.05:150;
figure
for j = 1:3
  wj = ws(j);
  s = dsolve(sprintf('D2y + y = cos(%g*t)', wj), 'y(0) = 0', 'Dy(0) = 0');
  sf = matlabFunction(s);
  yb = sf(tb);
  env = 2*abs(sin((1 - wj)*tb/2))/abs(1 - wj^2);
  assert(max(abs(yb - (cos(wj*tb) - cos(tb))/(1 - wj^2))) < 1e-9, 'beats closed form');
  assert(all(abs(yb) <= env + 1e-9), 'inside the envelope');
  fprintf('w = %.1f: max |y| = %.3f, bound 2/|1 - w^2| = %.3f, beat period 2 pi/|1 - w| = %.1f s\n', ...
          wj, max(abs(yb)), 2/abs(1 - wj^2), 2*pi/abs(1 - wj));
  subplot(3, 1, j)
  plot(tb, yb, 'b-', tb, env, 'r--', tb, -env, 'r--')
  grid on
  xlabel('Time t (s)')
  ylabel('Displacement y (m)')
  title(sprintf('m = 1, c = 0, k = 1, \\omega = %.1f', wj))
end

%% The amplitude curve
% The steady amplitude F/sqrt((k - m w^2)^2 + (c w)^2) against w: the
% smaller c, the taller and narrower the peak at w0 (for c = 0 it is
% infinite -- the linear growth above).
wa = linspace(0.2, 2, 361);
figure
hold on
for c = [0.1 0.25 0.5 1]
  semilogy(wa, 1./sqrt((1 - wa.^2).^2 + (c*wa).^2), 'LineWidth', 1.5)
end
hold off
grid on
xlabel('Forcing frequency \omega (rad/s)')
ylabel('Steady amplitude (m)')
title('m = 1, k = 1, F = 1: amplitude of y_{ss}')
legend('c = 0.1', 'c = 0.25', 'c = 0.5', 'c = 1')

%% Key results
fprintf('\nundamped: y = %s\n', char(yw));
fprintf('limit w -> sqrt(k/m): y = %s\n', char(Y));
fprintf('m = k = F = w = 1: steady amplitude 1/c = 10 (c = 0.1), 1 (c = 1); c = 0 grows as t/2\n');
