#!/usr/bin/env python3
"""Reference predictions of scikit-learn's classifiers for the impact classifiers' test.

A fixed synthetic training set shaped like the thesis' Figure 4.10 (standardised features
x1, x2 of eq. 4.8): many service loads near the origin with a tail of hard braking events,
mild special events further out, a few severe ones far out. The test set holds fresh
draws of the same classes, points spread evenly over the plane, and points where two
classes' densities are close (the boundaries, where classifiers disagree first); the label
of the last two parts is the class of the generating density.

Writes, into the folder given by --out (default: this script's folder):
  train.csv, test.csv             x1,x2,label
  sklearn_<name>.csv              label,p_service,p_mild,p_severe per row of test.csv,
                                  for lda, qda, nb, knn and logreg

The classifiers use the definitions ridescope's engine follows (classifier.h):
  lda     LinearDiscriminantAnalysis(): priors the class shares, pooled covariance / (n - K)
  qda     QuadraticDiscriminantAnalysis(): priors the class shares, covariances / (n_c - 1)
  nb      GaussianNB(): var_smoothing 1e-9 of the largest feature variance
  knn     KNeighborsClassifier(n_neighbors=1), Euclidean
  logreg  LogisticRegression(multinomial, C = 1 / 1e-4): ridescope's logreg_l2 = 1e-4 on
          the summed log-loss, intercepts not penalised

Run with Debian's python3-sklearn; the test ImpactReferenceScript checks that the files
here are what this script writes.
"""

import argparse
import os
import warnings

import numpy as np
from sklearn.discriminant_analysis import LinearDiscriminantAnalysis, QuadraticDiscriminantAnalysis
from sklearn.exceptions import ConvergenceWarning
from sklearn.linear_model import LogisticRegression
from sklearn.naive_bayes import GaussianNB
from sklearn.neighbors import KNeighborsClassifier

LABELS = ["service", "mild", "severe"]
SEED = 4510  # section 4.5, Figure 4.10

# (class, weight within the class, mean, covariance)
COMPONENTS = [
    (0, 0.9, [-0.3, -0.3], [[0.25, 0.15], [0.15, 0.25]]),  # service loads
    (0, 0.1, [1.5, 0.8], [[0.6, 0.2], [0.2, 0.4]]),  # hard braking: service, but larger
    (1, 1.0, [4.5, 4.0], [[2.0, 1.2], [1.2, 1.8]]),  # mild special events
    (2, 1.0, [11.5, 7.5], [[2.0, 0.8], [0.8, 1.5]]),  # severe special events
]
TRAIN_COUNTS = [1200, 120, 25]
TEST_COUNTS = [600, 60, 12]
TEST_SPREAD = 400  # points spread evenly over the box below
TEST_BOUNDARY = 300  # points of the box where the two largest class densities differ < e^1.5
BOX = ([-2.0, 15.0], [-2.0, 11.0])


def draw(rng, counts):
    xs, ys = [], []
    for c, n in enumerate(counts):
        parts = [comp for comp in COMPONENTS if comp[0] == c]
        sizes = [int(round(n * w)) for _, w, _, _ in parts]
        sizes[-1] = n - sum(sizes[:-1])
        for (_, _, mean, cov), k in zip(parts, sizes):
            xs.append(rng.multivariate_normal(mean, cov, size=k))
            ys.extend([c] * k)
    return np.round(np.vstack(xs), 6), np.array(ys)


def class_scores(x, counts):
    """Prior x density of each class at each point (the generating model)."""
    score = np.zeros((len(x), 3))
    for c, w, mean, cov in COMPONENTS:
        cov = np.array(cov)
        d = x - np.array(mean)
        q = np.einsum("ij,jk,ik->i", d, np.linalg.inv(cov), d)
        score[:, c] += counts[c] * w * np.exp(-0.5 * q) / (2 * np.pi * np.sqrt(np.linalg.det(cov)))
    return score


def write_table(path, x, y):
    with open(path, "w", newline="\n") as f:
        f.write("x1,x2,label\n")
        for (a, b), c in zip(x, y):
            f.write("%.6f,%.6f,%s\n" % (a, b, LABELS[c]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    out = parser.parse_args().out

    rng = np.random.RandomState(SEED)
    x_train, y_train = draw(rng, TRAIN_COUNTS)
    x_test, y_test = draw(rng, TEST_COUNTS)
    spread = np.round(np.column_stack([rng.uniform(*BOX[0], TEST_SPREAD), rng.uniform(*BOX[1], TEST_SPREAD)]), 6)
    candidates = np.round(np.column_stack([rng.uniform(*BOX[0], 200000), rng.uniform(*BOX[1], 200000)]), 6)
    with np.errstate(divide="ignore"):
        top2 = np.log(np.sort(class_scores(candidates, TRAIN_COUNTS), axis=1)[:, -2:])
    boundary = candidates[np.flatnonzero(top2[:, 1] - top2[:, 0] < 1.5)[:TEST_BOUNDARY]]
    x_test = np.vstack([x_test, spread, boundary])
    y_test = np.concatenate([y_test, class_scores(np.vstack([spread, boundary]), TRAIN_COUNTS).argmax(axis=1)])

    write_table(os.path.join(out, "train.csv"), x_train, y_train)
    write_table(os.path.join(out, "test.csv"), x_test, y_test)

    classifiers = {
        "lda": LinearDiscriminantAnalysis(),
        "qda": QuadraticDiscriminantAnalysis(),
        "nb": GaussianNB(),
        "knn": KNeighborsClassifier(n_neighbors=1),
        "logreg": LogisticRegression(multi_class="multinomial", C=1e4, solver="lbfgs", tol=1e-10, max_iter=100000),
    }
    for name, clf in classifiers.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ConvergenceWarning)
            clf.fit(x_train, y_train)
        p = clf.predict_proba(x_test)
        label = clf.predict(x_test)
        with open(os.path.join(out, "sklearn_%s.csv" % name), "w", newline="\n") as f:
            f.write("label,p_service,p_mild,p_severe\n")
            for c, row in zip(label, p):
                f.write("%s,%.12g,%.12g,%.12g\n" % (LABELS[c], row[0], row[1], row[2]))
        top2 = np.sort(p, axis=1)[:, -2:]
        near = int(np.sum(top2[:, 1] - top2[:, 0] < 0.2))
        print("%-7s test points whose two best posteriors lie within 0.2: %d of %d" % (name, near, len(p)))


if __name__ == "__main__":
    main()
