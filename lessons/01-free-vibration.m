%% Lesson 1: free vibration of a spring-mass system
% A mass m on a spring of stiffness k, with no damper and no applied force.
% Newton's second law for the displacement x(t), measured from the static
% equilibrium position, is
%
%     m x'' = -k x        that is        m x'' + k x = 0.
%
% Why measure from static equilibrium? Hanging the mass stretches the
% spring by s, with k s = m g. Measured from the unstretched spring, the
% law reads m x'' = m g - k (s + x) = -k x: gravity and the static spring
% force cancel exactly, which is why gravity drops out. (The course notes
% say the spring force "is taken as zero for ease in solution" -- it is
% not; only its static part k s is cancelled, by the weight.)
%
% The course's numbers: m = 10 kg, k = 160 N/m, released from x(0) = 0 m
% with velocity x'(0) = 6 m/s.
m = 10;      % mass (kg)
k = 160;     % spring stiffness (N/m)
wn = sqrt(k/m);   % natural frequency (rad/s)
fprintf('natural frequency wn = sqrt(k/m) = %g rad/s\n', wn);

%% Solving by hand
% Divide by m: x'' + 16 x = 0. Try x = e^(r t): r^2 + 16 = 0, r = +-4i.
% (The course notes write "D = +-4", dropping the i: real roots +-4 would
% give exponentials, not oscillation.) Complex roots +-i*wn give the real
% basis cos(4t), sin(4t), so
%
%     x(t) = C1 cos(4t) + C2 sin(4t),   x'(t) = -4 C1 sin(4t) + 4 C2 cos(4t).
%
% x(0) = 0 gives C1 = 0; x'(0) = 6 gives 4 C2 = 6, C2 = 3/2:
%
%     x(t) = 3/2 sin(4t)   (amplitude 1.5 m, period 2*pi/4 = pi/2 s).

%% The same with dsolve (MATLAB's legacy string form)
% D2x means x'' and Dx means x'. The conditions come as strings too; the
% last argument names the independent variable.
general = dsolve('D2x+16*x=0')
x1 = dsolve('D2x+16*x=0', 'Dx(0)=6', 'x(0)=0', 't')

% Check the answer against the hand derivation, and by substituting it
% back into the equation: the residual x'' + 16 x must vanish identically.
syms t
residual = simplify(diff(x1, t, 2) + 16*x1)
assert(isAlways(residual == 0), 'x(t) must satisfy x'''' + 16 x = 0');
tt = linspace(0, 15, 61);
xs = double(subs(x1, t, tt));
assert(max(abs(xs - 1.5*sin(4*tt))) < 1e-12, 'dsolve should give 3/2 sin(4t)');

%% A second, independent method: ode45
% Write the equation as a first-order system for y = [x; v]:
% x' = v, v' = -(k/m) x, and integrate numerically.
opts = odeset('RelTol', 1e-8, 'AbsTol', 1e-10);
[tn, yn] = ode45(@(t, y) [y(2); -(k/m)*y(1)], [0 15], [0; 6], opts);
err45 = max(abs(yn(:,1) - 1.5*sin(4*tn)));
fprintf('ode45 vs 3/2 sin(4t): max difference %.2e m at %d output times\n', err45, numel(tn));
assert(err45 < 1e-5, 'ode45 should agree with the closed form');

%% Plot displacement and velocity
% matlabFunction turns the symbolic answer into a fast numeric function.
xf = matlabFunction(x1);
vf = matlabFunction(diff(x1, t));
tp = 0:0.01:15;
figure
subplot(2, 1, 1)
plot(tp, xf(tp), 'b-', 'LineWidth', 1.5)
grid on
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('Free vibration: x(t) = 1.5 sin(4t)')
subplot(2, 1, 2)
plot(tp, vf(tp), 'r-', 'LineWidth', 1.5)
grid on
xlabel('Time t (s)')
ylabel('Velocity \dot{x} (m/s)')
title('Velocity: \dot{x}(t) = 6 cos(4t)')

%% Other initial conditions: pulled to x(0) = -2 m and released
% The symbolic form of dsolve: declare x as a function of t, write the
% equation with == and the conditions as a vector of equations.
% By hand: x(0) = C1 = -2 and x'(0) = 4 C2 = 0, so x(t) = -2 cos(4t).
syms x(t)
Dx = diff(x, t);
x2 = dsolve(m*diff(x, t, 2) + k*x == 0, [x(0) == -2, Dx(0) == 0])
xs2 = double(subs(x2, t, tt));
assert(max(abs(xs2 + 2*cos(4*tt))) < 1e-12, 'dsolve should give -2 cos(4t)');

% In general x(t) = A sin(wn t + phi) with amplitude
%     A = sqrt(x0^2 + (v0/wn)^2),     tan(phi) = wn x0 / v0.
% (The course notes print A = sqrt(wn^2 + x0^2 + v0^2)/wn; the wn^2 should
% multiply x0^2: A = sqrt(wn^2 x0^2 + v0^2)/wn.) For the two cases:
A1 = sqrt(0^2 + (6/wn)^2);     % 1.5 m
A2 = sqrt((-2)^2 + (0/wn)^2);  % 2 m
assert(abs(A1 - 1.5) < 1e-12 && abs(A2 - 2) < 1e-12, 'amplitudes');
assert(abs(max(abs(xs2)) - A2) < 1e-12, 'the cosine reaches its amplitude at t = 0');

% fplot draws a symbolic answer directly, no sampling by hand.
figure
fplot(x1, [tp(1) tp(end)], 'b-', 'LineWidth', 1.5)
hold on
fplot(x2, [tp(1) tp(end)], 'r--', 'LineWidth', 1.5)
hold off
grid on
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('Same system, two initial conditions')
legend('x(0) = 0, \dot{x}(0) = 6 m/s', 'x(0) = -2 m, \dot{x}(0) = 0')

%% Varying m and k: the period is 2*pi*sqrt(m/k)
% With m and k left as symbols (positive, as masses and stiffnesses are),
% dsolve shows how both enter: the frequency is sqrt(k/m), so a stiffer
% spring oscillates faster and a heavier mass slower.
syms M K positive
xMK = dsolve(M*diff(x, t, 2) + K*x == 0, [x(0) == 0, Dx(0) == 6])
% At M = 10, K = 160 it must reduce to the answer above.
assert(isAlways(simplify(subs(xMK, [M K], [10 160]) - 3/2*sin(4*t)) == 0), ...
       'the general answer should reduce to 3/2 sin(4t)');

% Measure the period numerically, without the formula: integrate with
% ode45, find where x crosses zero going upwards (linear interpolation
% between samples) and take the spacing of those crossings.
ms = [5 10 20 10 10];
ks = [160 160 160 80 320];
Tformula = 2*pi*sqrt(ms./ks);
Tmeasured = zeros(size(ms));
for j = 1:numel(ms)
  ts = 0:0.005:6;
  [~, y] = ode45(@(t, y) [y(2); -(ks(j)/ms(j))*y(1)], ts, [0; 6], opts);
  xj = y(:, 1)';
  up = find(xj(1:end-1) < 0 & xj(2:end) >= 0);
  tc = ts(up) - xj(up).*(ts(up+1) - ts(up))./(xj(up+1) - xj(up));
  Tmeasured(j) = mean(diff(tc));
end
fprintf('\n   m (kg)   k (N/m)   T = 2*pi*sqrt(m/k) (s)   T measured (s)\n');
fprintf('   %6g   %7g   %22.4f   %14.4f\n', [ms; ks; Tformula; Tmeasured]);
assert(all(abs(Tmeasured - Tformula) < 1e-3), 'measured periods should match 2*pi*sqrt(m/k)');
assert(abs(Tformula(2) - pi/2) < 1e-12, 'm = 10, k = 160 gives T = pi/2');

figure
subplot(1, 2, 1)
hold on
for j = 1:3
  plot(tp, 6/sqrt(ks(j)/ms(j))*sin(sqrt(ks(j)/ms(j))*tp), 'LineWidth', 1.5)
end
hold off
grid on
axis tight
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('k = 160 N/m, varying m')
legend('m = 5 kg', 'm = 10 kg', 'm = 20 kg')
subplot(1, 2, 2)
hold on
for j = [4 2 5]
  plot(tp, 6/sqrt(ks(j)/ms(j))*sin(sqrt(ks(j)/ms(j))*tp), 'LineWidth', 1.5)
end
hold off
grid on
axis tight
xlabel('Time t (s)')
ylabel('Displacement x (m)')
title('m = 10 kg, varying k')
legend('k = 80 N/m', 'k = 160 N/m', 'k = 320 N/m')

%% Key results
fprintf('\nx(t) with x(0) = 0,  x''(0) = 6 m/s:  x = %s\n', char(x1));
fprintf('x(t) with x(0) = -2 m, x''(0) = 0:    x = %s\n', char(x2));
fprintf('period 2*pi*sqrt(m/k) = %.4f s (m = 10 kg, k = 160 N/m)\n', Tformula(2));
