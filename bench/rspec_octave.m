% rspec_octave.m: Octave peer of bench/rspec.py: SD of every oscillator with
% filter() and the exact (ramp-invariant) recurrence coefficients.
% Usage: octave --no-gui --quiet bench/rspec_octave.m RECORD.txt OUT.txt
% Writes "seconds" and then the SD values (damping-major) to OUT.txt.
args = argv();
ag = load(args{1});
dt = 0.005; np = 300; zetas = [0.005 0.02 0.05 0.10 0.20];
T = exp(linspace(log(0.01), log(10), np)); T(end) = 10;
sd = zeros(numel(zetas), np);
t0 = cputime; % CPU time, as bench_rspec and rspec.py (the machine is shared)
for d = 1:numel(zetas)
  z = zetas(d);
  for p = 1:np
    w = 2*pi/T(p); s1 = sqrt(1 - z*z); wd = w*s1;
    e = exp(-z*w*dt); sn = sin(wd*dt); cs = cos(wd*dt); k = w*w;
    a11 = e*(z/s1*sn + cs); a12 = e*sn/wd; a21 = -e*w/s1*sn; a22 = e*(cs - z/s1*sn);
    b11 = (2*z/(w*dt) + e*(((1 - 2*z*z)/(wd*dt) - z/s1)*sn - (1 + 2*z/(w*dt))*cs))/k;
    b12 = (1 - 2*z/(w*dt) + e*((2*z*z - 1)/(wd*dt)*sn + 2*z/(w*dt)*cs))/k;
    b21 = (-1/dt + e*((w/s1 + z/(dt*s1))*sn + cs/dt))/k;
    b22 = (1 - e*(z/s1*sn + cs))/(k*dt);
    b = [-b12, -(b11 - a22*b12 + a12*b22), -(a12*b21 - a22*b11)];
    a = [1, -(a11 + a22), a11*a22 - a12*a21];
    sd(d, p) = max(abs(filter(b, a, ag)));
  end
end
t = cputime - t0;
f = fopen(args{2}, 'w');
fprintf(f, '%.17g\n', t);
fprintf(f, '%.17g\n', reshape(sd', [], 1));
fclose(f);
