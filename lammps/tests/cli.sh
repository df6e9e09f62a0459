# adhroll-lammps takes lmp's command line: -h prints adhroll's styles and LAMMPS's help (exit 0); without -in
# it reads the input from stdin; -var, -log and -screen behave as in lmp.
source "$(dirname "$0")/common.sh"
"$LMP" -h > help.txt
grep -q "fix ID group adhroll/wall zplane|xplane|yplane LO HI work W cohesion P0 modulus ESTAR" help.txt
grep -q "pair_style adhroll \[model table|exact\]" help.txt
grep -q "fix ID group adhroll/roll yplane YLO YHI" help.txt
grep -q "Large-scale Atomic/Molecular Massively Parallel Simulator" help.txt
echo "ok  : -h prints adhroll's styles and LAMMPS's help, exit 0"
echo 'print "ADHROLL_STDIN ${x}"' | "$LMP" -var x 42 -log stdin.log > stdin.out
grep -q "^ADHROLL_STDIN 42" stdin.out
grep -q "^ADHROLL_STDIN 42" stdin.log
echo "ok  : input from stdin, -var x 42, -log stdin.log"
printf 'print "ADHROLL_FILE ${x}"\n' > in.file
"$LMP" -in in.file -var x 7 -screen none -log file.log > file.out
test ! -s file.out
grep -q "^ADHROLL_FILE 7" file.log
echo "ok  : -in in.file, -screen none (nothing on stdout), -log file.log"
