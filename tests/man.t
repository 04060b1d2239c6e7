#!/usr/bin/env perl
# man.t -- the manual page: lint clean, and its PARAMETERS section is exactly
# what `railvib --params-doc man` prints (regenerate with man/update-params).
use strict;
use warnings;
use FindBin;
use lib "$FindBin::Bin/repl";
use RVTest;
use Test::More;

my $page = "$RVTest::ROOT/man/railvib.1";
my $text = RVTest::read_file($page);
ok(defined $text, 'man/railvib.1 exists') or BAIL_OUT('no manual page');

SKIP: {
    skip 'mandoc is not installed (make deps installs it)', 1
        unless system('sh', '-c', 'command -v mandoc >/dev/null 2>&1') == 0;
    my $lint = `mandoc -Tlint -W warning '$page' 2>&1`;
    ok($? == 0 && $lint eq '', 'mandoc -Tlint -W warning is clean') or diag($lint);
}

for my $sec (qw(NAME SYNOPSIS DESCRIPTION OPTIONS), 'LUA API', qw(PARAMETERS ENVIRONMENT FILES),
             'EXIT STATUS', 'EXAMPLES') {
    like($text, qr/^\.SH "?\Q$sec\E"?$/m, "section $sec");
}

my ($section) = $text =~ /^\.\\" BEGIN PARAMETERS[^\n]*\n(.*?)^\.\\" END PARAMETERS/ms;
ok(defined $section, 'the PARAMETERS section has its BEGIN and END markers');
my $r = RVTest::run(args => ['-E', '--params-doc', 'man'], env => RVTest::clean_env(RVTest::tmpdir()));
is($r->{status}, 0, 'railvib --params-doc man succeeds') or diag($r->{err});
is($section // '', $r->{out}, 'the PARAMETERS section matches railvib --params-doc man (run man/update-params)');

# every parameter name the program knows is documented in the section
my $names = RVTest::run(args => ['-E', '-e', 'print(table.concat(railvib.paramnames, " "))'],
                        env => RVTest::clean_env(RVTest::tmpdir()));
for my $n (split ' ', $names->{out}) {
    like($section // '', qr/^\.B \Q$n\E$/m, "parameter $n is in the page");
}

# the options the program accepts are in the page
for my $o (qw(-e -i -l -v -E -W -h --help --params-doc --)) {
    (my $roff = $o) =~ s/-/\\-/g;
    like($text, qr/^\.(?:B|BI|BR) (?:.*[\s"])?\Q$roff\E(?=[\s"]|$)/m, "option $o is documented");
}

# -h and the page's OPTIONS section list the same options
my $usage = RVTest::run(args => ['-h'], env => RVTest::clean_env(RVTest::tmpdir()));
my %inusage;
for (split /\n/, $usage->{out}) {
    next unless /^\s+(-[^\s,]*)(?:,\s+(--\S+))?/;
    $inusage{$_} = 1 for grep { defined } $1, $2;
}
my ($optsec) = $text =~ /^\.SH OPTIONS\n(.*?)^\.SH /ms;
my %inpage;
my @tp = ($optsec // '') =~ /^\.TP\n\.B[IR]? ([^\n]*)/mg;
for my $l (@tp) {
    $inpage{$1 =~ s/\\-/-/gr} = 1 while $l =~ /(?:^|[\s"])(\\-(?:\\-|[A-Za-z])*)/g;
}
is(join(' ', sort keys %inpage), join(' ', sort keys %inusage),
   'railvib -h and the OPTIONS section of the page list the same options');

done_testing();
