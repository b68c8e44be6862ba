# Tests of the command-line contracts and oracle comparisons live here;
# unit tests sit beside their module in src/<module>/test.
