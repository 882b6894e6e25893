//! Generic multi-stage optimal-control NLP and its structure-exploiting primal-dual interior-point solver.
