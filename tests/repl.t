#!/usr/bin/env perl
# repl.t -- the REPL through a real terminal: a private tmux server types at
# the prompt and reads the screen back (polling with a timeout, no fixed
# sleeps).  HOME and the XDG folders point into a temporary directory.
use strict;
use warnings;
use Fcntl qw(:flock);
use POSIX ();
use FindBin;
use lib "$FindBin::Bin/repl";
use RVTest;
use Test::More;
use Time::HiRes qw(sleep time);

my $prog = RVTest::program();
plan skip_all => "tmux is not installed (make deps installs it)" unless RVTest::have_tmux();
BAIL_OUT("no program at $prog (build it first)") unless -x $prog;

my $tmp = RVTest::tmpdir();
my $env = RVTest::clean_env($tmp);
my $home = $env->{HOME};
my $histfile = "$home/.local/state/railvib/history";
my $t = RVTest->new_tmux;
RVTest::write_file("$tmp/completion_target.lua", "return 1\n");
END { $t->kill_server if $t }

# ok() on a screen match, showing the screen when it fails.
sub see {
    my ($re, $name, $timeout) = @_;
    my $s = $t->wait_for($re, $timeout);
    ok(defined $s, $name) or diag("screen was:\n" . ($t->{last} // ''));
    return $s;
}

# A unique marker: print it and wait for it, so what follows is fresh.
my $mark = 0;
sub sync {
    my $m = "sync" . ++$mark;
    $t->line("print('$m' .. '!')");
    $t->wait_for(qr/^\Q$m\E!$/m);
    return $m;
}

# ---- start, banner, auto-print, continuation ---------------------------
$t->start($env);
see(qr/^railvib \d+\.\d+\S* \(Lua 5\.4[^)]*\).*\n>$/m, 'banner of one line, then the prompt');
$t->line('1+1');
see(qr/^> 1\+1\n2\n>$/m, 'an expression prints its value');
$t->line('"a".."b", 3');
see(qr/^"?ab"?\s+3$/m, 'several values print on one line');
$t->line('for i=1,2 do');
see(qr/^> for i=1,2 do\n>>$/m, 'an incomplete statement gets the continuation prompt');
$t->line('print(i*10) end');
see(qr/^>> print\(i\*10\) end\n10\n20\n>$/m, 'the continued statement runs');
$t->line('error("oops")');
see(qr/^stdin:1: oops\n>$/m, 'an error prints its message, no traceback');
$t->line('x = 42');
$t->line('x');
see(qr/^> x\n42\n>$/m, 'the REPL goes on after an error');
# a track function that fails: the message names the Omega, the REPL goes on
$t->line('vehicle():rms{speed = 200, track = function(O) if O > 1 then error("no data") end return 1e-7 end}');
see(qr/rms: track: the function failed at Omega = 1\.\d+ rad\/m: stdin:1: no data/, 'a failing track function: its Omega and message');
$t->line('print(6*9)');
see(qr/^54\n>$/m, 'and the REPL goes on');
# a carbody file that is not one: the message names it, the REPL goes on
$t->line('w = vehicle{carbody = "/dev/null"}; print(6*7)');
see(qr/^stdin:1: vehicle: carbody file '\/dev\/null': it is not a regular file .*\n>$/m, 'a bad carbody file: its message');
$t->line('print(w, 6*8)');
see(qr/^nil\s+48\n>$/m, 'and the REPL goes on, nothing made');

# ---- completion ---------------------------------------------------------
my $m = sync();
$t->line('v = vehicle()');
$t->type('v.kt');
$t->press('Tab');
see(qr/^> v\.ktr$/m, 'v.kt<Tab> completes a parameter name to v.ktr');
$t->press('Enter');
see(qr/^> v\.ktr\n\S.*\n>$/m, 'and the completed line runs');
$t->type('v.case = "un');
$t->press('Tab');
see(qr/^> v\.case = "undamped"$/m, 'v.case = "un<Tab> completes the case value and closes the quote');
$t->press('Enter');
$t->line('v.case');
see(qr/^> v\.case\n"?undamped"?\n>$/m, 'the completed value was set');
$t->type('v:nmv{at = "mi');
$t->press('Tab');
see(qr/^> v:nmv\{at = "middle"$/m, 'v:nmv{at = "mi<Tab> completes a point name');
$t->press('C-u');
$t->type('v:nmv{method = "en');
$t->press('Tab');
see(qr/^> v:nmv\{method = "en12299"$/m, 'v:nmv{method = "en<Tab> completes a comfort method (enums.method)');
$t->press('C-u');
$t->type('railvib.comfort(2, {scale = "spe');
$t->press('Tab');
see(qr/^> railvib\.comfort\(2, \{scale = "sperling"$/m, 'scale = "spe<Tab> completes a comfort scale (enums.scale)');
$t->press('C-u');
$t->type('railv');
$t->press('Tab');
see(qr/^> railvib$/m, 'a global name completes');
$t->type('.enu');
$t->press('Tab');
see(qr/^> railvib\.enums$/m, 'a field completes after "."');
$t->type('.ca');
$t->press('Tab');
see(qr/^> railvib\.enums\.case$/m, 'along a chain of tables');
$t->press('C-u');
$t->type('string.form');
$t->press('Tab');
see(qr/^> string\.format$/m, 'library functions complete (string.form -> string.format)');
$t->press('C-u');
$t->type('("x"):upp');
$t->press('Tab');
see(qr/^> \("x"\):upp$/m, 'no completion after a call or a parenthesis (nothing evaluated)');
$t->press('C-u');
$t->line('s = "abc"');
$t->type('s:upp');
$t->press('Tab');
see(qr/^> s:upper$/m, 'methods after ":" come from the metatable\'s __index (strings)');
$t->press('C-u');
$t->type('v:sw');
$t->press('Tab');
see(qr/^> v:sweep$/m, 'a vehicle method completes after ":"');
$t->press('C-u');
$t->type('help "swe');
$t->press('Tab');
see(qr/^> help "sweep"$/m, 'help topics complete inside help "');
$t->press('C-u');
$t->type("dofile('$tmp/compl");
$t->press('Tab');
see(qr/^> dofile\('\Q$tmp\E\/completion_target\.lua'$/m, 'file names complete in other strings');
$t->press('C-u');
$t->type('v:');
$t->press('Tab', 'Tab');
my $list = $t->wait_for(qr/^> v:\n(?:.*\n)*?> v:$/m);
my ($menu) = ($list // '') =~ /^> v:\n((?:.*\n)*?)> v:$/m;
ok(defined $menu && $menu =~ /\bsweep\b/ && $menu =~ /\bmodes\b/ && $menu !~ /\bktr\b/,
   'v:<Tab><Tab> lists the methods, not the parameters') or diag($t->{last} // $list);
$t->press('C-u');
$t->type('vehicle{kt');
$t->press('Tab');
see(qr/^> vehicle\{ktr =$/m, 'parameter names complete inside vehicle{, with " = "');
$t->press('C-u');
$t->type('v:rms{spe');
$t->press('Tab');
see(qr/^> v:rms\{speed =$/m, 'option names complete inside v:rms{, with " = "');
$t->press('C-u');

# The list readline shows for "$typed<Tab><Tab>" (a fresh marker first, so
# an earlier list of the same line is not read).
sub menu {
    my ($typed) = @_;
    sync();
    $t->type($typed);
    $t->press('Tab', 'Tab');
    my $s = $t->wait_for(qr/^> \Q$typed\E\n(?:.*\n)*?> \Q$typed\E$/m);
    my ($list) = ($s // '') =~ /^> \Q$typed\E\n((?:.*\n)*?)> \Q$typed\E$/m;
    $t->press('C-u');
    return $list // '';
}
# the settable parameters inside vehicle{, v:copy{, v:set{ (not kmc, which
# is derived and read-only); all readable names after v.
for my $typed ('vehicle{k', 'v:copy{k', 'v:set{k', 'v:sweep{k') {
    my $l = menu($typed);
    ok($l =~ /\bktr\b/ && $l =~ /\bkps\b/ && $l !~ /\bkmc\b/,
       "$typed<Tab><Tab> offers the settable parameters, not kmc") or diag($l);
}
my $l = menu('v.k');
ok($l =~ /\bktr\b/ && $l =~ /\bkmc\b/, 'v.k<Tab><Tab> offers the readable ones, kmc too') or diag($l);
$t->type('v:set{zeta');
$t->press('Tab');
see(qr/^> v:set\{zeta_c =$/m, 'v:set{zeta<Tab> completes zeta_c (derived, settable)');
$t->press('C-u');
$t->type('v:sweep{ord');
$t->press('Tab');
see(qr/^> v:sweep\{order =$/m, 'v:sweep{ord<Tab> completes order (railvib.options.sweep)');
$t->press('C-u');

# hostile tables: numeric keys, cycles, __index and __pairs that raise,
# a __complete that raises or returns junk
$t->line('h = setmetatable({[1] = 1, [2.5] = 2, [true] = 3, zeta1 = 1, zeta2 = 2}, '
       . '{__index = function() error("no index") end, __pairs = function() error("no pairs") end})');
$t->line('h.self = h; c = {}; c.c = c; setmetatable(c, {__index = c})');
$t->line('u = setmetatable({}, {__complete = function() error("bad") end, __index = function() error("x") end})');
$t->line('w = setmetatable({}, {__complete = function() return {1, {}, "wname", nil, "wother"} end})');
$m = sync();
$t->type('h.se');
$t->press('Tab');
see(qr/^> h\.self$/m, 'completion in a table with numeric keys, a raising __index and __pairs');
$t->type('.self.ze');
$t->press('Tab');
see(qr/^> h\.self\.self\.zeta$/m, 'and through a cycle');
$t->press('C-u');
$t->type('c.c.c.c.c.c.c.c.c.c.c.c.c.c');
$t->press('Tab');
see(qr/^> c(?:\.c){13}$/m, 'a table whose __index is itself does not loop');
$t->press('C-u');
$t->type('u.');
$t->press('Tab', 'Tab');
see(qr/^> u\.$/m, 'a raising __complete offers nothing ...');
$t->press('C-u');
$t->type('w.wn');
$t->press('Tab');
see(qr/^> w\.wname$/m, '... a list with junk in it offers its strings');
$t->press('C-u');
$t->line('print("still" .. " alive")');
see(qr/^still alive$/m, 'the REPL works after completing in hostile tables');

# ---- Ctrl-C --------------------------------------------------------------
$m = sync();
$t->type('print("never" .. "run")');
$t->press('C-c');
see(qr/^> print\("never" \.\. "run"\)\^C\n>$/m, 'Ctrl-C at the prompt drops the line and stays');
$t->line('for i = 1, 3 do');
see(qr/^>>$/m, 'a continuation prompt ...');
$t->press('C-c');
see(qr/^>> \^C\n>$/m, '... Ctrl-C there drops the whole statement');
$t->line('print(6*7)');
see(qr/^42\n>$/m, 'and the next line runs normally');
unlike($t->screen, qr/^neverrun$/m, 'the dropped line never ran');

$t->line('print("loop" .. "ing") while true do end');
see(qr/^looping$/m, 'a Lua infinite loop runs');
$t->press('C-c');
see(qr/interrupted!(?:.*\n)*?>$/m, 'Ctrl-C interrupts a Lua loop with a message');
$t->line('print("after" .. " loop")');
see(qr/^after loop\n>$/m, 'the prompt works after the interrupted loop');

$t->line('print("sweep" .. "ing") t = v:sweep{speed = {1, 400, 0.01}, ktr = {10e6, 20e6, 1e6}}');
see(qr/^sweeping$/m, 'a long sweep starts');
# Ctrl-C only once it is in its C loop (the point of the test): its progress
# bar, drawn there after 0.5 s on a terminal, says so
see(qr/^sweep \[/m, 'the sweep shows its progress bar');
$t->press('C-c');
see(qr/^>$/m, 'Ctrl-C stops a running sweep and the prompt comes back', 10);
see(qr/^interrupted: \d+ of 438911 rows kept \(partial\)\n>$/m,
    'the prompt says the assigned result is partial, and how many rows it kept');
$t->line('print(t.partial, t.rows.first, t.rows.last < t.rows.total, 2^10)');
see(qr/^true\s+1\s+true\s+1024(?:\.0)?\n>$/m,
    'the interrupted sweep kept the rows it did, marked partial (help "sweep"), and the prompt works');
# the same bar and line for a Monte Carlo run
$t->line('m = v:montecarlo{n = 1000000, params = {kss = {"normal", 1e6, 1e5}}, speed = {100, 200, 1}}');
see(qr/^montecarlo \[/m, 'a long Monte Carlo run shows the progress bar');
$t->press('C-c');
see(qr/^interrupted: \d+ of 1000000 samples kept \(partial\)\n>$/m,
    'Ctrl-C keeps the samples done and says so at the prompt');
$t->line('print(m.partial, #m.values == m.rows.last, m.rows.last < 1000000, 2^10)');
see(qr/^true\s+true\s+true\s+1024(?:\.0)?\n>$/m, 'the result holds those samples, marked partial');

# Ctrl-C inside plot(): the library reads its argument through its own
# pcalls, which must let the interrupt through (an __index that loops; it
# makes a file when it starts, so the Ctrl-C comes while it runs)
my $inplot = "$tmp/inplot";
$t->line("P = setmetatable({}, {__index = function() io.open('$inplot', 'w'):close() while true do end end})");
$m = sync();
$t->line('plot(P) print("carried" .. " on")');
{
    my $limit = time + $RVTest::TIMEOUT;
    sleep 0.02 until -e $inplot || time > $limit;
}
ok(-e $inplot, 'plot() reads an object whose __index loops');
$t->press('C-c');
my $ps = see(qr/^\Q> plot(P) print("carried" .. " on")\E\n(?:.*\n)*?.*interrupted!\n(?:.*\n)*?>$/m,
             'Ctrl-C during plot() reports "interrupted!" and returns to the prompt');
unlike($t->after("sync$mark!"), qr/^carried on$/m, 'the statement does not carry on after plot()');
$t->line('print("after" .. " plot")');
see(qr/^after plot\n>$/m, 'the prompt works after the interrupted plot');

# ---- Ctrl-D at the continuation prompt ------------------------------------
$m = sync();
$t->line('for i = 1, 2 do');
see(qr/^>>$/m, 'a continuation prompt ...');
$t->press('C-d');
see(qr/^>>\nstdin:1: 'end' expected near <eof>\n>$/m,
    '... Ctrl-D there drops the statement with its syntax error, back at the first prompt (as lua.c)');
$t->line('print(6*8)');
see(qr/^48\n>$/m, 'and the session goes on');

# ---- the prompt is bounded -----------------------------------------------------
$t->line('_PROMPT = string.rep("p", 1e6)');
see(qr/^p{256}$/m, 'a prompt of a megabyte is cut to 256 bytes (readline would spin for minutes)');
$t->line('_PROMPT = nil');
see(qr/^p{256}_PROMPT = nil\n>$/m, 'and the default prompt comes back');

# ---- history, Ctrl-D ------------------------------------------------------
$t->line('hist_a = 1');
$t->line('hist_a = 1');
$t->line('hist_b = 2');
$m = sync();
my $h = RVTest::read_file($histfile);
ok(defined $h, "the history file is created with its folders ($histfile)");
$h //= '';
like($h, qr/^#\d+\n1\+1\n#\d+\n"a"\.\."b", 3\n#\d+\nfor i=1,2 do\nprint\(i\*10\) end\n#\d+\n/m,
     'statements are written to it as they are entered, one entry each (a timestamp line, then its lines)');
like($h, qr/^hist_a = 1\n#\d+\nhist_b = 2\n/m, 'with no consecutive duplicates');
unlike($h, qr/never/, 'a line dropped by Ctrl-C is not in it');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'Ctrl-D exits with status 0');

$t->start($env);
see(qr/^>$/m, 'a new session starts');
$t->press('Up');
see(qr/^> \Qprint('$m' .. '!')\E$/m, 'Up recalls the last line of the previous session');
$t->press('Up', 'Up');
see(qr/^> hist_a = 1$/m, 'and earlier ones, duplicates folded');
$t->press('C-u');
# ---- a statement on several lines is one history entry -------------------
$t->line('for i=1,2 do');
$t->line('print(i+100)');
$t->line('end');
see(qr/^>> end\n101\n102\n>$/m, 'a statement on three lines runs');
like(RVTest::read_file($histfile) // '', qr/^#\d+\nfor i=1,2 do\nprint\(i\+100\)\nend\n\z/m,
     'it is appended to the history file at once, as one entry with its newlines');
$m = sync();
$t->press('Up', 'Up');
see(qr/^> for i=1,2 do\nprint\(i\+100\)\nend$/m, 'Up recalls the whole statement, not its last line');
$t->press('Enter');
see(qr/^end\n101\n102\n>$/m, 'and Enter runs it whole again');
$t->press('Up');
see(qr/^> for i=1,2 do\nprint\(i\+100\)\nend$/m, 'the statement run again is the newest entry');
$t->press('C-u');
$t->line('print("bye") os.exit(3)');
see(qr/^bye\n\[exit 3\]$/m, 'os.exit in the REPL exits with its status');
like(RVTest::read_file($histfile) // '', qr/^print\("bye"\) os\.exit\(3\)$/m,
     'the line that called os.exit is in the history');
$t->start($env);
see(qr/^>$/m, 'another session starts');
$t->press('Up', 'Up');
see(qr/^> for i=1,2 do\nprint\(i\+100\)\nend$/m, 'the multi-line entry is read back whole from the file');
$t->press('C-u', 'C-d');
see(qr/^\[exit 0\]$/m, 'and exits');

my $h2 = "$tmp/elsewhere/deep/hist";
$t->start({ %$env, RAILVIB_HISTORY =>$h2 });
see(qr/^>$/m, 'RAILVIB_HISTORY session starts');
$t->line('print("other" .. " file")');
see(qr/^other file$/m, 'runs a line');
like(RVTest::read_file($h2) // '', qr/^print\("other" \.\. " file"\)$/m,
     'RAILVIB_HISTORY names the history file (folders created)');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');

$t->start({ %$env, XDG_STATE_HOME => "$tmp/state" });
see(qr/^>$/m, 'an XDG_STATE_HOME session starts');
$t->line('print("xdg" .. " state")');
see(qr/^xdg state$/m, 'runs a line');
like(RVTest::read_file("$tmp/state/railvib/history") // '', qr/^print\("xdg" \.\. " state"\)$/m,
     'the history goes to $XDG_STATE_HOME/railvib/history');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');

my $big = join '', map { "line$_ = $_\n" } 1 .. 1200;
RVTest::write_file("$tmp/bighist", $big);
$t->start({ %$env, RAILVIB_HISTORY => "$tmp/bighist" });
see(qr/^>$/m, 'a session with a long history file starts');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');
my $bh = RVTest::read_file("$tmp/bighist") // '';
my @entries = $bh =~ /^#\d+\n([^\n]*)\n/mg;
ok(@entries == 1000 && $entries[0] eq 'line201 = 201' && $entries[-1] eq 'line1200 = 1200'
   && $bh =~ /\A#railvib history 2\n#\d+\n/ && $bh !~ /^line200 = 200$/m,
   'an old one-line-per-entry file is rewritten in the current format, its newest 1000 entries kept ('
   . scalar(@entries) . ')');

# a file of multi-line entries is cut at entry boundaries, never inside one
my $mbig = join '', map { "#1700000000\nfor i=1,$_ do\nend\n" } 1 .. 1200;
RVTest::write_file("$tmp/mbighist", $mbig);
$t->start({ %$env, RAILVIB_HISTORY => "$tmp/mbighist" });
see(qr/^>$/m, 'a session with a long multi-line history file starts');
$t->press('Up');
see(qr/^> for i=1,1200 do\nend$/m, 'Up recalls its newest multi-line entry whole');
$t->press('C-u', 'C-d');
see(qr/^\[exit 0\]$/m, 'and exits');
$bh = RVTest::read_file("$tmp/mbighist") // '';
my @ml = $bh =~ /^#\d+\nfor i=1,(\d+) do\nend\n/mg;
ok(@ml == 1000 && $ml[0] == 201 && $ml[-1] == 1200
   && $bh =~ /\A#railvib history 2\n#1700000000\nfor i=1,201 do\nend\n/,
   'the file (readline\'s format, as earlier versions wrote) keeps its newest 1000 entries whole, '
   . 'in the current format (' . scalar(@ml) . ')');

# a history file that is a symbolic link is rewritten through it: the
# target converted (and appended to), the link left a link
RVTest::write_file("$tmp/linked/target", "old_a = 1\nold_b = 2\n");
symlink("$tmp/linked/target", "$tmp/histlink") or die "symlink: $!";
$t->start({ %$env, RAILVIB_HISTORY => "$tmp/histlink" });
see(qr/^>$/m, 'a session with a history file that is a symbolic link starts');
$t->line('print("through" .. " the link")');
see(qr/^through the link$/m, 'runs a line');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');
ok(-l "$tmp/histlink", 'the symbolic link is still a link after the file was converted');
like(RVTest::read_file("$tmp/linked/target") // '',
     qr/\A#railvib history 2\n#\d+\nold_a = 1\n#\d+\nold_b = 2\n#\d+\nprint\("through" \.\. " the link"\)\n\z/,
     'its target was converted and appended to');
opendir(my $ld, "$tmp/linked") or die "$tmp/linked: $!";
is(join(' ', sort grep { !/^\.\.?$/ } readdir $ld), 'target', 'no temporary file is left beside it');
closedir $ld;

# sessions sharing the file take its lock: an entry waits while another
# holds it, and lands after what that other one wrote
my $shared = "$tmp/shared/hist";
$t->start({ %$env, RAILVIB_HISTORY => $shared });
see(qr/^>$/m, 'a session on a shared history file starts');
open(my $other, '>>', $shared) or die "$shared: $!";
flock($other, LOCK_EX) or die "flock: $!";
$t->line('print("after" .. " the lock")');
ok(!defined $t->wait_for(qr/^after the lock$/m, 2), 'a statement waits while another session holds the lock');
syswrite($other, "#1700000000\nfrom_other = 1\n");
close $other;
see(qr/^after the lock$/m, 'and runs when it is released');
like(RVTest::read_file($shared) // '', qr/^from_other = 1\n#\d+\nprint\("after" \.\. " the lock"\)\n\z/m,
     'its entry comes after the other session\'s');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');

# ---- history: an entry's lines that start with '#' -----------------------
# (readline's format took "#123" for a timestamp: the entry split in two
# and that line was lost)
my $hh = "$tmp/hashhist";
$t->start({ %$env, RAILVIB_HISTORY => $hh });
see(qr/^>$/m, 'a session starts');
$t->line('x = [[');
$t->line('#123 not a timestamp');
$t->line('##two]]');
$t->line('print(#x)');
see(qr/^26\n>$/m, 'a long string with lines starting with # runs');
like(RVTest::read_file($hh) // '', qr/^#\d+\nx = \[\[\n##123 not a timestamp\n###two\]\]\n#\d+\nprint\(#x\)\n\z/m,
     'in the file, an entry\'s line that starts with # has one more before it');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');
$t->start({ %$env, RAILVIB_HISTORY => $hh });
see(qr/^>$/m, 'a new session starts');
$t->press('Up', 'Up');
see(qr/^> x = \[\[\n#123 not a timestamp\n##two\]\]$/m, 'Up recalls that entry whole, its lines as typed');
$t->press('Enter');
$t->line('print(#x)');
see(qr/^26\n>$/m, 'and it runs the same');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');

# ---- history: a write that fails is undone -------------------------------
SKIP: {
    skip 'no prlimit (util-linux) to limit the file size', 7
        unless system('sh', '-c', 'command -v prlimit >/dev/null 2>&1') == 0;
    my $fh = "$tmp/fullhist";
    my $before = "#railvib history 2\n#1700000000\nold = 1\n";
    RVTest::write_file($fh, $before);
    # room for one short entry more: as a full disk, the next write is cut short
    my $limit = length($before) + 30;
    $t->start_cmd({ %$env, RAILVIB_HISTORY => $fh },
                  "trap '' XFSZ; prlimit --fsize=$limit " . RVTest::shquote($prog));
    see(qr/^>$/m, 'a session with little room for its history file starts');
    $t->line('a = 1');
    $t->line('b = "' . ('x' x 100) . '"');
    see(qr/^railvib: history file \Q$fh\E: cannot write: File too large \(history not saved\)\n>$/m,
        'an entry that does not fit: the error is reported');
    like(RVTest::read_file($fh) // '', qr/\A\Q$before\E#\d+\na = 1\n\z/,
         'and the file is cut back: no half entry');
    $t->line('print(b:len())');
    see(qr/^100\n>$/m, 'the session goes on');
    $t->press('C-d');
    see(qr/^\[exit 0\]$/m, 'and exits');
    $t->start({ %$env, RAILVIB_HISTORY => $fh });
    $t->line('c = 3');
    $t->press('Up', 'Up');
    see(qr/^> a = 1$/m, 'the next session reads the whole entries back');
    $t->press('C-u', 'C-d');
    like(RVTest::read_file($fh) // '', qr/\A\Q$before\E#\d+\na = 1\n#\d+\nc = 3\n\z/,
         'and appends to it cleanly');
}

# ---- history: only a regular file -------------------------------------------
my $fifo = "$tmp/histfifo";
POSIX::mkfifo($fifo, 0600) or die "mkfifo: $!";
$t->start({ %$env, RAILVIB_HISTORY => $fifo });
see(qr/^railvib: history file \Q$fifo\E: not a regular file \(history not saved\)\n>$/m,
    'a FIFO as the history file: a warning, not a start that blocks');
$t->line('print(2+2)');
see(qr/^4\n>$/m, 'the REPL works without history');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');
$t->start({ %$env, RAILVIB_HISTORY => '/dev/null' });
see(qr/Ctrl-D exits\n>$/m, 'RAILVIB_HISTORY=/dev/null: no history, and no warning');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits');

# ---- Ctrl-Z and fg: the terminal mode comes back ------------------------
SKIP: {
    skip 'no bash for job control', 4 unless $t->start_shell({ %$env, RAILVIB_HISTORY => '' });
    $t->wait_for(qr/^sh\$$/m);
    $t->line(RVTest::shquote($prog));
    see(qr/^>$/m, 'started from an interactive shell');
    $t->press('C-z');
    see(qr/Stopped.*\n(?:.*\n)*?sh\$$/m, 'Ctrl-Z at the prompt stops it');
    $t->line('fg');
    $t->type('vehicle{kt');
    $t->press('Tab');
    see(qr/^> vehicle\{ktr =$/m, 'after fg the line is edited again (Tab completes)');
    $t->press('C-u');
    $t->line('3+4');
    see(qr/^> 3\+4\n7\n>$/m, 'and lines run, echoed once');
    $t->press('C-d');
}

# ---- work inside readline can be stopped -----------------------------------
# A __complete that never returns runs inside readline, where the prompt
# blocks signals: Ctrl-C stops it and drops the line; SIGTERM and SIGHUP end
# the program.  It makes a file when it starts, so the signal comes while it
# runs.
my $spin = "$tmp/spinning";
my $stopenv = { %$env, RAILVIB_HISTORY => "$tmp/stophist" };
sub spin_session {
    $t->start($stopenv);
    see(qr/^>$/m, 'a session starts');
    $t->line("X = setmetatable({}, {__complete = function() io.open('$spin', 'w'):close() while true do end end})");
    $t->line('print("pid=" .. io.open("/proc/self/stat"):read("n"))');
    my $s = see(qr/^pid=\d+$/m, 'it says its process id');
    my ($pid) = ($s // '') =~ /^pid=(\d+)$/m;
    return $pid;
}
sub spin {
    unlink $spin;
    sync();
    $t->type('X.');
    $t->press('Tab');
    my $limit = time + $RVTest::TIMEOUT;
    sleep 0.02 until -e $spin || time > $limit;
    ok(-e $spin, 'X.<Tab> runs a __complete that loops');
}
spin_session();
spin();
$t->press('C-c');
see(qr/^> X\.\^C\n>$/m, 'Ctrl-C stops a looping __complete and drops the line');
$t->line('print(6*6)');
see(qr/^36\n>$/m, 'and the prompt works');
spin();
$t->press('C-c');
see(qr/^> X\.\^C\n>$/m, 'a second time too (the handler is armed again)');
$t->type('vehicle{kt');
$t->press('Tab');
see(qr/^> vehicle\{ktr =$/m, 'and completion still works');
$t->press('C-u');
for my $case (['TERM', 143], ['HUP', 129]) {
    my ($sig, $code) = @$case;
    my $pid = spin_session();
    spin();
    kill $sig, $pid if $pid;
    see(qr/^\[exit $code\]$/m, "SIG$sig ends the program while a __complete loops");
    like(RVTest::read_file("$tmp/stophist") // '', qr/^X = setmetatable/m,
         'the statements entered before are in the history file');
}

# ---- the prompt's habits on a terminal (src/repl/rvr_sugar.h) ------------------
$t->start($env);
see(qr/^>$/m, 'habits: a session starts');
$t->line('speedy = 1; sparse = 2');
$t->type('v = vehicle(); v:rms{sp');
$t->press('Tab');
see(qr/^> v = vehicle\(\); v:rms\{speed =$/m, 'inside an option table the options come first, with " = "');
$t->press('C-u');
$t->type('x = {sp');
$t->press('Tab', 'Tab');
see(qr/^sparse\s+speedy\s*\n> x = \{sp$/m, 'in a table of no method: the globals, as before');
$t->press('C-u');
$t->type('21 * 2');
$t->tmux('send-keys', '-t', $t->{target}, '-l', '\;');  # tmux reads a bare ; as its own separator
$t->press('Enter');
$t->line('_');
see(qr/^> 21 \* 2;\n> _\n42\n>$/m, 'a trailing ; prints nothing; _ holds the result');
$t->line('?hab');
see(qr/^filters -- the paper's filters(?:.*\n)*?>$/m, '?hab shows help "filters"');
$t->line('help()');
see(qr/^:$/m, 'help() longer than the terminal (30 rows) is paged by less');
$t->press('q');
see(qr/^> help\(\)\n>$/m, 'q leaves the pager, back at the prompt');
$t->line('help "nmv"');
see(qr/^nmv -- (?:.*\n)*?>$/m, 'a topic shorter than the terminal is printed');
$t->line('help');
see(qr/^:$/m, 'help alone lists the topics (paged), not "function: 0x..."');
$t->press('q');
see(qr/^> help\n>$/m, '... and q leaves the pager');
$t->line('v = vehicle()');
$t->line('v:modes');
see(qr/^> v:modes\nstdin:1: a method call needs its arguments: v:modes\(\) \(or v:modes\{\.\.\.\} with options\)\n>$/m,
    'a method without () says so at once, with the line as meant, not ">>"');
$t->line('prefix_alpha = 1');
$t->line('prefix_beta = 2');
$t->line('print("other")');
$t->type('prefix_a');
$t->press('Up');
see(qr/^> prefix_alpha = 1$/m, 'Up searches the history by the typed prefix');
$t->press('C-u');
$t->press('Up');
see(qr/^> print\("other"\)$/m, 'Up on an empty line recalls the last entry, as before');
$t->press('C-u');
$t->line('railvib.traceback = true');
$t->line('error("tb")');
see(qr/^stdin:1: tb\nstack traceback:\n(?:.*\n)*?>$/m, 'railvib.traceback = true: the traceback is back');
$t->line('exit');
see(qr/^\[exit 0\]$/m, 'exit leaves the REPL');

# ---- tables page at 80x24, their header kept ---------------------------------
# A table taller than the terminal goes through less as help does, its title
# and column titles again at the top of each page; it wraps at words to the
# terminal's width; a sweep prints ktr in MN/m as its plot labels it.
$t->{size} = [80, 24];
$t->start($env);
see(qr/^>$/m, 'tables: a session at 80x24');
$t->line('v = vehicle()');
$t->line('v:params()');
my $pg = $t->wait_for(qr/^:$/m, undef, visible => 1);
ok(defined $pg && $pg =~ /\Acase: damped\nname\s+symbol\s+value\s+unit\s+kind\s+meaning\n-+/,
   'v:params() taller than 24 rows is paged, header on top') or diag($t->{last} // $pg);
ok(defined $pg && $pg =~ /^\s{20,}of inertia$/m && $pg !~ /^.{81}/m,
   'v:params() wraps its meanings at words within 80 columns') or diag($pg // '');
$t->press('Space');
$pg = $t->wait_for(qr/\Acase: damped\nname\s+symbol.*\n-+.*\n(?!mc\s)/, undef, visible => 1);
ok(defined $pg, 'the second page starts with the header again') or diag($t->{last} // '');
$t->press('q');
see(qr/^> v:params\(\)\n>$/m, 'q leaves the table\'s pager, back at the prompt');
$t->line('t = v:sweep{speed = {10, 200, 10}, ktr = {10e6, 20e6, 5e6}, what = "rms"}');
see(qr/^> t = v:sweep.*\n>$/m, 'a sweep of 60 rows');
$t->line('t');
$pg = $t->wait_for(qr/^:$/m, undef, visible => 1);
ok(defined $pg && $pg =~ /\Asweep: 20 speeds x 3 combinations \(ktr\)\nktr \(MN\/m\)\s+speed \(km\/h\)\s+rms middle\n/
   && $pg =~ /^\s+10\s+10\s+0\.\d+$/m && $pg !~ /e\+07/,
   'a sweep pages with its header, ktr in MN/m') or diag($t->{last} // $pg);
$t->press('Space');
$pg = $t->wait_for(qr/\Asweep: 20 speeds.*\nktr \(MN\/m\).*\n-+.*\n\s+1[05]\s/, undef, visible => 1);
ok(defined $pg, 'the sweep\'s header stays at the top of the next page') or diag($t->{last} // '');
$t->press('q');
see(qr/^> t\n>$/m, 'q: back at the prompt');
$t->line('exit');
see(qr/^\[exit 0\]$/m, 'exit leaves the REPL');
delete $t->{size};

# ---- a pager that leaves early ----------------------------------------------
# q in less before all the text is written: the write meets a closed pipe.  A
# stand-in less that reads one line and leaves, and a text more than a pipe
# holds, make it certain; the REPL must go on, with no message.
RVTest::write_file("$tmp/pager/less", "#!/bin/sh\nhead -n 1 >/dev/null\n");
chmod 0755, "$tmp/pager/less";
$t->start({ %$env, PATH => "$tmp/pager:$env->{PATH}" });
see(qr/^>$/m, 'pager: a session with a pager that leaves after one line');
$t->line('require("railvib.prompt").page(("x"):rep(99, " ") .. ("\\n" .. ("y"):rep(99)):rep(2000))');
my $s = see(qr/^> require.*\n>$/m, 'a pager gone before 200 kB are written: the REPL goes on');
unlike($s // '', qr/error|broken pipe|\[exit/i, '... with no message');
$t->line('help()');
$s = see(qr/^> help\(\)\n>$/m, 'help() into a pager that leaves at once: back at the prompt');
unlike($s // '', qr/error|broken pipe|\[exit/i, '... with no message');
$t->line('print(6*7)');
see(qr/^> print\(6\*7\)\n42\n>$/m, 'and the REPL goes on');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'and exits 0 at the end');

# ---- init file, -i ---------------------------------------------------------
RVTest::write_file("$home/.config/railvib/init.lua", "greeting = 'hello from init'\n");
$t->start($env);
$t->line('greeting');
see(qr/^"?hello from init"?$/m, 'the init file in ~/.config/railvib runs at start');
$t->press('C-d');
RVTest::write_file("$tmp/xdg/railvib/init.lua", "error('broken init')\n");
$t->start({ %$env, XDG_CONFIG_HOME => "$tmp/xdg" });
see(qr/broken init(?:.*\n)*?>$/m, 'an error in the init file ($XDG_CONFIG_HOME) is reported ...');
$t->line('print(1 + 2)');
see(qr/^3\n>$/m, '... and the REPL starts anyway');
$t->press('C-d');

RVTest::write_file("$tmp/script.lua", "from_script = 'set by ' .. arg[0]:match('[^/]*\$')\nprint('script ran')\n");
$t->start($env, '-i', "$tmp/script.lua");
see(qr/^script ran\n(?:.*\n)*?>$/m, '-i runs the script, then the REPL');
$t->line('from_script');
see(qr/^"?set by script\.lua"?$/m, 'with the script\'s globals');
$t->press('C-d');
see(qr/^\[exit 0\]$/m, 'exit 0');

$t->start($env, "$tmp/script.lua");
see(qr/^script ran\n\[exit 0\]$/m, 'without -i a script on a terminal runs and exits');
RVTest::write_file("$tmp/bad.lua", "local x = 1\nerror('bad script')\n");
$t->start($env, "$tmp/bad.lua");
see(qr/^railvib: \S*bad\.lua:2: bad script\nstack traceback:\n(?:.*\n)*?\[exit 1\]$/m,
    'a script error: file:line: message, a traceback, exit 1');
$t->start($env, '-x');
see(qr/^railvib: unrecognized option '-x'\nusage: railvib .*\n(?:.*\n)*?\[exit 2\]$/m, 'a usage error exits 2');

$t->stop;
done_testing();
