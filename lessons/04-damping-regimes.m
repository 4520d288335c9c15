%% Lesson 4: under-, critically and overdamped responses to a constant force
% A mass m = 4 kg on a spring k = 12 N/m with a damper B, starting at rest
% at x = 0, is pushed by a constant force F = 36 N from t = 0:
%
%     4 x'' + B x' + 12 x = 36,     x(0) = 0,  x'(0) = 0.
%
% Whatever B is, the mass ends at the static deflection F/k = 36/12 = 3 m.
% How it gets there depends on the damping ratio
%
%     zeta = B/(2 sqrt(k m)) = B/(2 sqrt(48)) = B/(8 sqrt(3)),   wn = sqrt(k/m) = sqrt(3).
%
% The course's three cases: B = 8 (zeta = 1/sqrt(3) = 0.577, underdamped),
% B = 8 sqrt(3) = 13.856 (zeta = 1, critical) and B = 20 (zeta = 1.443, overdamped).
m = 4; k = 12; F = 36;
Bs = [8, 8*sqrt(3), 20];
zetas = Bs/(2*sqrt(k*m));
wn = sqrt(k/m);
xstatic = F/k;
assert(abs(zetas(2) - 1) < 1e-12, 'B = 8 sqrt(3) is critical damping');

%% The closed forms by hand
% Every solution is x = 3 + (homogeneous part), with constants from rest.
% Underdamped, B = 8:  x'' + 2x' + 3x = 9, r = -1 +- i sqrt(2),
%     x = 3 - 3 e^(-t) (cos(sqrt(2) t) + sin(sqrt(2) t)/sqrt(2)).
% Critical, B = 8 sqrt(3):  r = -sqrt(3) twice,
%     x = 3 - 3 (1 + sqrt(3) t) e^(-sqrt(3) t).
% Overdamped, B = 20:  x'' + 5x' + 3x = 9, r = (-5 +- sqrt(13))/2 = -0.6972, -4.3028;
% x = 3 + a e^(r1 t) + c e^(r2 t) with a + c = -3 and r1 a + r2 c = 0:
%     a = 3 r2/(r1 - r2) = -3.5800,   c = -3 - a = 0.5800.
% (The course's "case i", 0.3240 e^(-5.54t) - 3.3240 e^(-0.54t) + 3, has
% exponents whose product is 3 = k/m, as it must, but whose sum is -6.08 =
% -B/m, so it belongs to B = 24.3 N s/m, not to B = 20.)
r1 = (-5 + sqrt(13))/2; r2 = (-5 - sqrt(13))/2;
a = 3*r2/(r1 - r2); c = -3 - a;
hand = {@(t) 3 - 3*exp(-t).*(cos(sqrt(2)*t) + sin(sqrt(2)*t)/sqrt(2)), ...
        @(t) 3 - 3*(1 + sqrt(3)*t).*exp(-sqrt(3)*t), ...
        @(t) 3 + a*exp(r1*t) + c*exp(r2*t)};

%% The closed forms from dsolve
% B is passed exactly: 8*sqrt(sym(3)) keeps the square root symbolic, so
% dsolve sees a true double root (a rounded 13.8564 would give two close
% real roots instead).
syms x(t)
Dx = diff(x, t);
Bsym = [sym(8), 8*sqrt(sym(3)), sym(20)];
names = {'underdamped', 'critically damped', 'overdamped'};
sols = cell(1, 3);
tt = linspace(0, 10, 101);
for j = 1:3
  sols{j} = dsolve(m*diff(x, t, 2) + Bsym(j)*Dx + k*x == F, [x(0) == 0, Dx(0) == 0]);
  fprintf('B = %7.4f (zeta = %.4f, %s):\n   x(t) = %s\n', Bs(j), zetas(j), names{j}, char(sols{j}));
  xj = double(subs(sols{j}, t, tt));
  assert(max(abs(xj - hand{j}(tt))) < 1e-12, ['dsolve vs hand, ' names{j}]);
end

% A numerical check of all three with ode45.
opts = odeset('RelTol', 1e-9, 'AbsTol', 1e-12);
for j = 1:3
  [tn, yn] = ode45(@(t, y) [y(2); (F - Bs(j)*y(2) - k*y(1))/m], [0 10], [0; 0], opts);
  assert(max(abs(yn(:,1) - hand{j}(tn))) < 1e-6, ['ode45 vs closed form, ' names{j}]);
end

%% One plot of all three
tp = 0:0.01:10;
styles = {'b-', 'g-', 'r-'};
figure
hold on
for j = 1:3
  plot(tp, hand{j}(tp), styles{j}, 'LineWidth', 1.5)
end
plot([0 10], [3 3], 'k:')
hold off
grid on
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('4x'''' + Bx'' + 12x = 36 from rest')
legend('B = 8 (underdamped)', 'B = 8\surd3 (critical)', 'B = 20 (overdamped)', 'static deflection F/k', 'Location', 'southeast')

%% Overshoot and settling
% Only the underdamped system overshoots. Its first peak is at
% Tp = pi/wd = pi/sqrt(2) s and the overshoot fraction is
% exp(-zeta pi/sqrt(1 - zeta^2)) = exp(-pi/sqrt(2)) = 0.1084, so the peak
% is 3 (1 + 0.1084) = 3.3253 m.
xu = hand{1}(tp);
[xpeak, ip] = max(xu);
fprintf('\nunderdamped peak %.4f m at t = %.2f s (hand: %.4f m at %.4f s)\n', ...
        xpeak, tp(ip), 3*(1 + exp(-pi/sqrt(2))), pi/sqrt(2));
assert(abs(xpeak - 3*(1 + exp(-pi/sqrt(2)))) < 1e-4, 'peak value');
assert(abs(tp(ip) - pi/sqrt(2)) < 0.01, 'peak time');

% Settling: the course finds the time t1 after which |y| < 0.01 with
%     for i=1:length(y), m(i)=max(abs(y(i:end))); end; i = find(m<0.01); i = i(1);
% which takes O(n^2) work (and overwrites the mass m!). The same answer in
% one pass: the last sample still outside the band. Here the band is 2% of
% the final value, |x - 3| < 0.06. Reference values, found by root-finding
% on the closed forms with SciPy: 3.4042 s, 3.3682 s, 5.8644 s.
ts = 0:0.001:10;
Tsettle = zeros(1, 3);
for j = 1:3
  outside = find(abs(hand{j}(ts) - xstatic) > 0.02*xstatic, 1, 'last');
  Tsettle(j) = ts(outside + 1);
end
assert(all(abs(Tsettle - [3.4042 3.3682 5.8644]) < 2e-3), 'settling times');
fprintf('2%% settling times: %.3f s, %.3f s, %.3f s\n', Tsettle);
% Critical damping is the fastest approach without overshoot; heavier
% damping (B = 20) is sluggish: its slow root r1 = -0.697 governs.

%% A formula for the wrong regime (course notes, question 2b)
% The notes take m = 10 kg, k = 160 N/m, c = 300 N s/m, x0 = 0.4 mm,
% v0 = -1 mm/s, compute zeta = c/(2 m wn) = 3.75 -- overdamped -- and then
% plot the CRITICALLY damped formula x = (x0 + (v0 + wn x0) t) e^(-wn t).
% That form solves x'' + 2 wn x' + wn^2 x = 0 only. Here x'' + 30x' + 16x
% with that x equals (x'' + 8x' + 16x) + 22x' = 22 x', not 0.
syms tau
wn2 = 4; x0 = 0.4/1000; v0 = -1/1000;
zeta2 = 300/(2*10*wn2);
assert(abs(zeta2 - 3.75) < 1e-12, 'zeta = 3.75');
xcrit = (sym(x0) + (sym(v0) + wn2*sym(x0))*tau)*exp(-wn2*tau);
res = simplify(diff(xcrit, tau, 2) + 30*diff(xcrit, tau) + 16*xcrit - 22*diff(xcrit, tau));
assert(isAlways(res == 0), 'the residual of the critical form is 22 x''');
% The right answer: r^2 + 30 r + 16 = 0, r = -15 +- sqrt(209) = -0.5436, -29.456.
xover = dsolve('10*D2x + 300*Dx + 160*x = 0', 'x(0) = 0.4/1000', 'Dx(0) = -1/1000')
ro = [-15 + sqrt(209), -15 - sqrt(209)];
co = [ro(2) -1; -ro(1) 1]*[x0; v0]/(ro(2) - ro(1));   % x0 = c1 + c2, v0 = r1 c1 + r2 c2
xo_hand = @(t) co(1)*exp(ro(1)*t) + co(2)*exp(ro(2)*t);
tq = [0 0.5 1 2 4];
xq = double(subs(xover, t, tq));
assert(max(abs(xq - xo_hand(tq))) < 1e-15, 'dsolve vs hand, c = 300');
xc = (x0 + (v0 + wn2*x0)*tq).*exp(-wn2*tq);
fprintf('\n   t (s)   overdamped x (mm)   course''s formula (mm)\n');
fprintf('   %5.1f   %17.5f   %21.5f\n', [tq; 1000*xq; 1000*xc]);
% At t = 1 s the course's curve is already 12 times too small: the true
% motion creeps back on the slow root e^(-0.54 t), much slower than e^(-4t).

figure
tp2 = linspace(0, 4, 100);
plot(tp2, 1000*xo_hand(tp2), 'b-', 'LineWidth', 1.5)
hold on
plot(tp2, 1000*(x0 + (v0 + wn2*x0)*tp2).*exp(-wn2*tp2), 'r--', 'LineWidth', 1.5)
hold off
grid on
xlabel('Time t (s)')
ylabel('Displacement x (mm)')
title('c = 300 N s/m (\zeta = 3.75)')
legend('overdamped solution (dsolve)', 'critically damped formula (course)')

%% Key results
fprintf('\n   B (N s/m)   zeta     x(2 s) (m)   settles (2%%) at\n');
fprintf('   %9.4f   %.4f   %10.4f   %.3f s\n', [Bs; zetas; [hand{1}(2) hand{2}(2) hand{3}(2)]; Tsettle]);
