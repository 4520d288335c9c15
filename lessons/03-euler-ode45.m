%% Lesson 3: Euler's method, the exact solution and ode45
% Most differential equations have no closed form, so we step through time
% numerically. This lesson measures how good the simplest method is, and
% why MATLAB's adaptive ode45 is the everyday tool.
%
% The course's test problem:  y' = t + y,  y(0) = 6,  on 0 <= t <= 1.

%% The exact solution
% By hand: y' - y = t is linear; multiply by the integrating factor e^(-t):
% (y e^(-t))' = t e^(-t), so y e^(-t) = -(t + 1) e^(-t) + C, that is
% y = C e^t - t - 1, and y(0) = 6 gives C = 7:   y(t) = 7 e^t - t - 1.
ysol = dsolve('Dy = t + y', 'y(0) = 6', 't')
syms t
assert(isAlways(simplify(ysol - (7*exp(t) - t - 1)) == 0), 'exact solution 7e^t - t - 1');
yexact = matlabFunction(ysol);
y1 = 7*exp(1) - 2;     % y(1) = 7e - 2 = 17.0279
fprintf('exact y(1) = 7e - 2 = %.6f\n', y1);

%% Euler's method
% Replace y' by the forward difference (Y(i) - Y(i-1))/h:
%     Y(i) = Y(i-1) + h f(T(i-1), Y(i-1)),   T(i) = T(i-1) + h.
% The course's loop needs three repairs before it runs correctly:
%  * T(1) = t(0); Y(1) = y(0); -- MATLAB arrays start at index 1, and t, y
%    are not even defined there: write T(1) = t0; Y(1) = y0;
%  * for i = 2:n with n = (tn - t0)/h stops at T(n) = tn - h, one step
%    short of tn: the loop must run to n + 1;
%  * ylable is a typo for ylabel (and inline(vectorize(sol)) is obsolete:
%    matlabFunction(sol) does the job).
try
  t0 = 0;
  T(1) = t0(0);
catch err
  fprintf('T(1) = t(0) fails: %s\n', err.message);
end
f = @(t, y) t + y;
t0 = 0; y0 = 6; tn = 1;
h = 0.1;
n = round((tn - t0)/h);
T = zeros(1, n+1); Y = zeros(1, n+1);
T(1) = t0; Y(1) = y0;
for i = 2:n+1
  Y(i) = Y(i-1) + h*feval(f, T(i-1), Y(i-1));
  T(i) = T(i-1) + h;
end
figure
tp = linspace(0, 1, 101);
plot(tp, yexact(tp), 'b-', 'LineWidth', 1.5)
hold on
plot(T, Y, 'ro-')
hold off
grid on
xlabel('Time t (s)')
ylabel('y(t)')
title('y'' = t + y, y(0) = 6: Euler with h = 0.1 vs exact')
legend('Exact solution 7e^t - t - 1', 'Euler, h = 0.1', 'Location', 'northwest')

%% How the error depends on h
% For this equation Euler's method can be solved exactly too. With
% z = y + t + 1 the equation is z' = z, and one Euler step gives
% z(i) = z(i-1) + h z(i-1) = (1 + h) z(i-1). So after N = 1/h steps
% Y_N = 7 (1 + h)^N - 2, and the error at t = 1 is exactly
%
%     E(h) = 7 (e - (1 + h)^(1/h))  ~  (7e/2) h  as h -> 0:
%
% first order -- halve h and the error halves. The course used h = 0.1,
% 0.002 and 0.001; here is a wider sweep.
hs = [0.1 0.05 0.025 0.0125 0.002 0.001];
errs = zeros(size(hs));
for j = 1:numel(hs)
  h = hs(j);
  n = round((tn - t0)/h);
  Yj = y0; Tj = t0;
  for i = 1:n
    Yj = Yj + h*f(Tj, Yj);
    Tj = Tj + h;
  end
  errs(j) = abs(Yj - yexact(tn));
end
Ehand = 7*(exp(1) - (1 + hs).^(1./hs));
fprintf('\n       h     Euler y(1)    error       7(e-(1+h)^(1/h))   error/h\n');
fprintf('  %6.4f   %11.6f   %9.6f   %16.6f   %7.4f\n', [hs; y1 - errs; errs; Ehand; errs./hs]);
assert(max(abs(errs - Ehand)./Ehand) < 1e-9, 'Euler errors should match the exact error formula');
slope = polyfit(log(hs), log(errs), 1);
fprintf('fitted slope of log(error) vs log(h): %.3f (first order: 1)\n', slope(1));
assert(abs(slope(1) - 1) < 0.05, 'Euler is first order');
assert(abs(errs(end)/hs(end) - 7*exp(1)/2) < 0.05, 'error/h tends to 7e/2 = 9.51');

figure
loglog(hs, errs, 'bo-', 'LineWidth', 1.5)
hold on
loglog(hs, 7*exp(1)/2*hs, 'k--')
hold off
grid on
xlabel('Step size h (s)')
ylabel('Error |Y_N - y(1)|')
title('Euler''s method is first order')
legend('Euler error at t = 1', 'slope 1: (7e/2) h', 'Location', 'northwest')

%% ode45 on the same problem
% ode45 chooses its own steps to meet a tolerance (RelTol 1e-3 and AbsTol
% 1e-6 by default); its error is far below Euler's with h = 0.001.
[t45, y45] = ode45(f, [0 1], 6);
e45 = abs(y45(end) - y1);
fprintf('\node45: y(1) = %.6f, error %.2e with %d output points\n', y45(end), e45, numel(t45));
assert(e45 < errs(end)/10, 'ode45 beats Euler with h = 0.001');

%% ode45 vs ode23 on the oscillator x'' + 16x = 0, x(0) = 0, x'(0) = 6
% The course's first-order system: x1' = x2, x2' = -16 x1 (the exact answer
% is 1.5 sin 4t, lesson 1). ode45 is a 5th/4th order pair, ode23 a 3rd/2nd
% order pair: at the same tolerance ode23 needs many more steps.
% 'Stats','on' prints the work each solver did.
F = @(t, x) [x(2); -16*x(1)];
opts = odeset('Stats', 'on');
disp('ode45:')
s45 = ode45(F, [0 15], [0; 6], opts);
disp('ode23:')
s23 = ode23(F, [0 15], [0; 6], opts);
tq = linspace(0, 15, 301);
err45 = max(abs(deval(s45, tq, 1) - 1.5*sin(4*tq)));
err23 = max(abs(deval(s23, tq, 1) - 1.5*sin(4*tq)));
fprintf('\n          steps   failed   f-evals   max |x - 1.5 sin 4t|\n');
fprintf('ode45  %7d  %7d  %8d   %.2e\n', s45.stats.nsteps, s45.stats.nfailed, s45.stats.nfevals, err45);
fprintf('ode23  %7d  %7d  %8d   %.2e\n', s23.stats.nsteps, s23.stats.nfailed, s23.stats.nfevals, err23);
assert(s23.stats.nsteps > 2*s45.stats.nsteps, 'ode23 takes more steps than ode45');
% Each successful Dormand-Prince step costs 6 new evaluations (the 7th is
% reused), plus 1 at the start: nfevals = 6 (nsteps + nfailed) + 1.
assert(s45.stats.nfevals == 6*(s45.stats.nsteps + s45.stats.nfailed) + 1, 'ode45 evaluation count');
% Bogacki-Shampine: 3 new evaluations per attempt, plus 1 at the start.
assert(s23.stats.nfevals == 3*(s23.stats.nsteps + s23.stats.nfailed) + 1, 'ode23 evaluation count');
assert(err45 < 0.02 && err23 < 0.1, 'both stay near the exact solution at default tolerances');

figure
plot(tq, 1.5*sin(4*tq), 'k-', 'LineWidth', 1)
hold on
plot(s45.x, s45.y(1,:), 'bo', s23.x, s23.y(1,:), 'r.')
hold off
grid on
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('x'''' + 16x = 0: the steps ode45 and ode23 take')
legend('exact 1.5 sin 4t', 'ode45 steps', 'ode23 steps')

%% Euler on the oscillator, and the semi-implicit fix
% Forward Euler on x' = v, v' = -x (m = k = 1) multiplies x^2 + v^2 by
% exactly 1 + h^2 every step (the step matrix [1 h; -h 1] has that norm),
% so the energy E = (x^2 + v^2)/2 grows without bound.
% The semi-implicit (symplectic) Euler updates v first and then x with the
% NEW v. It conserves Q = x^2 + v^2 - h x v exactly, and since
% |x v| <= (x^2 + v^2)/2, the energy stays in
%     [Q/(2 (1 + h/2)), Q/(2 (1 - h/2))].
% The course's "Function 3" meant to do this but reads v(i+1) before it is
% computed (the arrays are preallocated with zeros):
%     a(i+1) = -k*x(i)/m;  x(i+1) = x(i) + v(i+1)*ts;  v(i+1) = v(i) + a(i)*ts;
% so every x(i+1) = x(i) + 0*ts and the mass never moves: x = 1 for all t.
m = 1; k = 1; timef = 60; n = 1000; ts = timef/n;
v = zeros(1, n+1); x = zeros(1, n+1); tt = zeros(1, n+1); a = zeros(1, n+1);
v(1) = 0; x(1) = 1;
for i = 1:n                        % the course's loop, as printed
  tt(i+1) = tt(i) + ts;
  a(i+1) = -k*x(i)/m;
  x(i+1) = x(i) + v(i+1)*ts;
  v(i+1) = v(i) + a(i)*ts;
end
assert(all(x == 1), 'the course loop never moves the mass');
xs = zeros(1, n+1); vs = zeros(1, n+1); xs(1) = 1;    % semi-implicit Euler, fixed
xe = zeros(1, n+1); ve = zeros(1, n+1); xe(1) = 1;    % forward Euler
for i = 1:n
  vs(i+1) = vs(i) - ts*k*xs(i)/m;
  xs(i+1) = xs(i) + ts*vs(i+1);
  ve(i+1) = ve(i) - ts*k*xe(i)/m;
  xe(i+1) = xe(i) + ts*ve(i);
end
Es = (xs.^2 + vs.^2)/2;
Ee = (xe.^2 + ve.^2)/2;
Q = xs.^2 + vs.^2 - ts*xs.*vs;
assert(max(abs(Q - 1)) < 1e-12, 'semi-implicit Euler conserves x^2 + v^2 - h x v');
assert(min(Es) >= 1/(2*(1 + ts/2)) - 1e-12 && max(Es) <= 1/(2*(1 - ts/2)) + 1e-12, 'energy bounds');
assert(abs(Ee(end) - 0.5*(1 + ts^2)^n) < 1e-9*Ee(end), 'forward Euler energy grows by (1 + h^2) per step');
% odelab's euler_cromer is the same method:
[tc, yc] = euler_cromer(@(t, y) [y(2); -k*y(1)/m], [0 timef], [1; 0], ts);
assert(max(abs(yc(:,1)' - xs)) < 1e-12, 'euler_cromer should match the loop');
fprintf('\nsemi-implicit Euler: E in [%.5f, %.5f] J; forward Euler: E(60) = %.1f J\n', min(Es), max(Es), Ee(end));

figure
plot(tt, xe, 'r-', tt, xs, 'b-', tt, x, 'k--', tt, cos(tt), 'g:', 'LineWidth', 1.2)
grid on
axis([0 60 -3 3])
xlabel('Time t (s)')
ylabel('Position x (m)')
title('x'''' + x = 0, h = 0.06')
legend('forward Euler (grows)', 'semi-implicit Euler', 'course loop (stuck at 1)', 'exact cos t')

%% Key results
fprintf('\nEuler error at t = 1: %.4f (h = 0.1) ... %.5f (h = 0.001), slope %.3f\n', errs(1), errs(end), slope(1));
fprintf('ode45 %d steps vs ode23 %d steps on the oscillator\n', s45.stats.nsteps, s23.stats.nsteps);
