%% Lesson 9: three masses in series -- a quarter-car-and-driver suspension
% Three masses hang in a chain: ceiling -- k1, c1 -- m1 -- k2, c2 -- m2 --
% k3, c3 -- m3. The course's numbers: m1 = m2 = m3 = 100 kg,
% k1 = 4000, k2 = 2000, k3 = 1000 N/m, c1 = 5, c2 = 10, c3 = 15 N s/m.
% (Gravity only shifts the equilibrium; x1, x2, x3 are measured from it.)
m1 = 100; m2 = 100; m3 = 100;
k1 = 4000; k2 = 2000; k3 = 1000;
c1 = 5; c2 = 10; c3 = 15;

%% Equations of motion, by Lagrange's method
% Spring 2 is stretched by x2 - x1 and spring 3 by x3 - x2, so
%     T = (m1 x1'^2 + m2 x2'^2 + m3 x3'^2)/2
%     V = (k1 x1^2 + k2 (x2 - x1)^2 + k3 (x3 - x2)^2)/2
%     D = (c1 x1'^2 + c2 (x2' - x1')^2 + c3 (x3' - x2')^2)/2   (Rayleigh)
% The course writes U = (k1 x1^2 + k2 x2^2 + k3 x3^2)/2 and
% D = (C1 x1' + C2 x2' + C3 x3')/2: without the differences the springs
% would not couple the masses at all, and a dissipation function must be
% quadratic in the velocities. Its Newton equations also have the damper
% signs wrong: M1 x1'' = -(C1 - C2) x1' + ..., where the matrix it then
% writes (correctly) has C1 + C2.
syms x1(t) x2(t) x3(t)
syms M1 M2 M3 K1 K2 K3 C1 C2 C3 positive
T = (M1*diff(x1, t)^2 + M2*diff(x2, t)^2 + M3*diff(x3, t)^2)/2;
V = (K1*x1^2 + K2*(x2 - x1)^2 + K3*(x3 - x2)^2)/2;
D = (C1*diff(x1, t)^2 + C2*(diff(x2, t) - diff(x1, t))^2 + C3*(diff(x3, t) - diff(x2, t))^2)/2;
eqs = lagrange(T, V, D, [x1, x2, x3], t);
[Ms, Cs, Ks] = mck(eqs, [x1, x2, x3])
% By hand (Newton on each mass) the stiffness matrix is
%     K = [k1+k2  -k2  0;  -k2  k2+k3  -k3;  0  -k3  k3],
% and C has the same pattern in c1, c2, c3. Both are symmetric.
Khand = [K1+K2, -K2, 0; -K2, K2+K3, -K3; 0, -K3, K3];
assert(all(all(isAlways(Ks == Khand))), 'Lagrange K equals the hand K');
assert(all(all(isAlways(Cs == [C1+C2, -C2, 0; -C2, C2+C3, -C3; 0, -C3, C3]))), 'Lagrange C');

M = double(subs(Ms, [M1 M2 M3], [m1 m2 m3]));
K = double(subs(Ks, [K1 K2 K3], [k1 k2 k3]));
C = double(subs(Cs, [C1 C2 C3], [c1 c2 c3]));

%% Natural frequencies and mode shapes
% det(K - lambda M) = 0 with lambda = w^2. Here M = 100 I, so lambda are the
% eigenvalues of M\K = [60 -20 0; -20 30 -10; 0 -10 10]. By hand, its
% characteristic polynomial is lambda^3 - 100 lambda^2 + 2200 lambda - 8000:
%   trace 60 + 30 + 10 = 100; 2-by-2 principal minors (1800 - 400) +
%   (600 - 0) + (300 - 100) = 2200; determinant 60 (300 - 100) - 20 (200) = 8000.
[Vm, Dm] = eig(K, M);
w = sqrt(diag(Dm));
fHz = w/(2*pi);
whand = sqrt(sort(roots([1 -100 2200 -8000])));
assert(max(abs(w - whand)) < 1e-9, 'eig(K, M) vs the characteristic polynomial');
assert(max(abs(fHz - [0.3386; 0.7979; 1.3348])) < 5e-5, 'frequencies 0.3386, 0.7979, 1.3348 Hz');
assert(norm(K*Vm - M*Vm*Dm) < 1e-9 && norm(Vm'*M*Vm - eye(3)) < 1e-12, 'eigenpairs, mass-normalised');
fprintf('natural frequencies: %.4f  %.4f  %.4f rad/s  =  %.4f  %.4f  %.4f Hz\n', w, fHz);
% Mode shapes, scaled so that the top mass moves by 1:
shapes = Vm./Vm(1, :)
% Mode 1: all three masses in phase, the driver (m3) moving most. Mode 2:
% m3 against m1 and m2. Mode 3: m1 and m2 against each other, m3 almost still.
assert(all(shapes(:, 1) > 0) && shapes(3, 2) < 0 && shapes(2, 3) < 0 && abs(shapes(3, 3)) < 0.1, 'mode shape signs');

%% The course's stiffness matrix
% The course types K_matrix = [k1+k2, k2, 0; -k2, k2+k3, -k3; 0, -k3, k3]:
% K(1,2) = +k2 breaks the symmetry. eig warns, and the "natural
% frequencies" of this impossible spring network come out complex. Its
% characteristic polynomial is lambda^3 - 100 lambda^2 + 3000 lambda - 16000
% (the (1,2) minor becomes 1800 + 400 and the determinant 12000 + 4000).
Kwrong = [k1+k2, k2, 0; -k2, k2+k3, -k3; 0, -k3, k3];
assert(~issymmetric(Kwrong), 'the course K is not symmetric');
[Vw, Dw] = eig(Kwrong, M);
lw = diag(Dw);
assert(max(abs(sort(abs(lw)) - sort(abs(roots([1 -100 3000 -16000]))))) < 1e-9, 'wrong K polynomial');
assert(sum(abs(imag(lw)) > 1e-6) == 2, 'the wrong K gives a complex pair');
fwrong = sqrt(lw)/(2*pi);
fprintf('with the course''s K: f = %s Hz\n', strtrim(sprintf('%.4f%+.4fi  ', [real(fwrong.'); imag(fwrong.')])));
% (The course's own ode45 right-hand side uses the correct coupling, so its
% free responses are right while its frequencies and FRFs used the wrong K.)

%% Free response for six initial conditions (ode45)
% State y = [x1 x2 x3 x1' x2' x3'], y' = A y with A = [0 I; -M\K -M\C].
% Each start is 0.1 m (or 0.1 m/s) on one coordinate, as in the course.
% Independent check: the exact solution y(t) = W e^(L t) W^(-1) y0 from
% the eigenvalues L and eigenvectors W of A.
A = [zeros(3), eye(3); -M\K, -M\C];
[W, L] = eig(A);
lam = diag(L);
tspan = 0:0.05:20;
labels = {'x_1(0) = 0.1', 'x_2(0) = 0.1', 'x_3(0) = 0.1', ...
          '\dot{x}_1(0) = 0.1', '\dot{x}_2(0) = 0.1', '\dot{x}_3(0) = 0.1'};
opts = odeset('RelTol', 1e-8, 'AbsTol', 1e-10);
figure
for j = 1:6
  y0 = zeros(6, 1); y0(j) = 0.1;
  [tn, y] = ode45(@(t, y) A*y, tspan, y0, opts);
  yex = real(W*(exp(lam*tn').*(W\y0)));
  assert(max(max(abs(y' - yex))) < 1e-6, ['free response ' labels{j}]);
  subplot(2, 3, j)
  plot(tn, y(:, 1), tn, y(:, 2), tn, y(:, 3))
  grid on
  xlabel('Time t (s)')
  ylabel('Displacement (m)')
  title(labels{j})
  legend('m_1', 'm_2', 'm_3')
end
% The real parts of the eigenvalues of A are the decay rates zeta*wn of the
% three modes; light damping (zeta < 3%) keeps the masses ringing for long.
r = modal(M, C, K);
fprintf('modal damping ratios: %.4f  %.4f  %.4f\n', r.zeta);
assert(all(r.zeta > 0 & r.zeta < 0.03), 'light damping');

%% Frequency response functions
% H(w) = (K - w^2 M + i w C)^(-1): H(i,j) is the displacement of mass i per
% unit force on mass j. The course plots it against w in rad/s but labels
% the axis "Frequency [Hz]" -- the peaks are at 2.13, 5.01, 8.39 rad/s,
% i.e. 0.34, 0.80, 1.33 Hz. The label must say rad/s (or divide w by 2 pi).
wf = linspace(0, 12, 2401);
H = frf(M, C, K, wf);
Hw = frf(M, C, Kwrong, wf);
H11 = abs(squeeze(H(1, 1, :)))';
Hw11 = abs(squeeze(Hw(1, 1, :)))';
ispeak = @(a) find(a(2:end-1) > a(1:end-2) & a(2:end-1) > a(3:end)) + 1;
pk = wf(ispeak(H11));
pkw = wf(ispeak(Hw11));
fprintf('|H11| peaks at %s rad/s (correct K); at %s rad/s (course''s K)\n', ...
        strtrim(sprintf('%.3f ', pk)), strtrim(sprintf('%.3f ', pkw)));
assert(numel(pk) == 3 && max(abs(pk - w')) < 0.02, 'three FRF peaks at the natural frequencies');
% The course remarks that "some plots only show 2 peaks": with its K, H11 does.
assert(numel(pkw) == 2, 'the wrong K gives two peaks in H11');
% At w = 0 the receptance is the static flexibility K^(-1).
assert(norm(H(:, :, 1) - inv(K)) < 1e-12, 'static limit');

figure
names = {'H_{11}', 'H_{21}', 'H_{31}'};
for i = 1:3
  subplot(2, 3, i)
  semilogy(wf, abs(squeeze(H(i, 1, :))), 'b-', wf, abs(squeeze(Hw(i, 1, :))), 'r:')
  grid on
  xlabel('Frequency \omega (rad/s)')
  ylabel('Magnitude (m/N)')
  title(['|' names{i} '|'])
  if i == 1
    legend('correct K', 'course''s K')
  end
  subplot(2, 3, i + 3)
  plot(wf, angle(squeeze(H(i, 1, :)))*180/pi, 'b-')
  grid on
  xlabel('Frequency \omega (rad/s)')
  ylabel('Phase (deg)')
  title(['\angle ' names{i}])
end

%% Key results
fprintf('\nnatural frequencies (Hz): %.4f  %.4f  %.4f\n', fHz);
fprintf('FRF peaks (rad/s):        %.3f  %.3f  %.3f\n', pk);
