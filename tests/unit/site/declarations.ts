// The public API of the files the Quelltext page shows (src/site/build/quelltext.ts), read with
// the TypeScript compiler API: every exported class with its constructor, methods (their overload
// signatures where there are some), fields and parameter properties, and every exported
// function. The signature test (signatures.test.ts) holds the chapter texts against it.
import ts from 'typescript';

export interface Parameter {
  /** As written, without a leading underscore: TypeScript's mark of a parameter the body does not use (`_gl`). */
  readonly name: string;
  /** The default value's source text (`1` in `a = 1`), or undefined. */
  readonly initializer: string | undefined;
  /** May be left out in a call: it has a default or a `?`, or it is a rest parameter. */
  readonly optional: boolean;
  readonly rest: boolean;
}

export interface Declared {
  /** 'Transform.rotateM', 'Vec3.constructor', 'Vec3.x', 'initShaders'. */
  readonly key: string;
  readonly kind: 'constructor' | 'method' | 'property' | 'function';
  readonly isStatic: boolean;
  /** The parameter lists a caller may use: the overload signatures, or the one declaration. Empty for a property. */
  readonly signatures: readonly (readonly Parameter[])[];
  /** Where it is declared, e.g. 'src/gl/transform.ts:41'. */
  readonly at: string;
}

const hasModifier = (node: ts.Node, kind: ts.SyntaxKind): boolean =>
  ts.canHaveModifiers(node) && (ts.getModifiers(node) ?? []).some((m) => m.kind === kind);
const isHidden = (node: ts.ClassElement | ts.ParameterDeclaration): boolean =>
  hasModifier(node, ts.SyntaxKind.PrivateKeyword) || hasModifier(node, ts.SyntaxKind.ProtectedKeyword) || (node.name !== undefined && ts.isPrivateIdentifier(node.name));

function parameterOf(p: ts.ParameterDeclaration, sf: ts.SourceFile): Parameter {
  return {
    name: p.name.getText(sf).replace(/^_(?=\w)/, ''),
    initializer: p.initializer?.getText(sf),
    optional: p.initializer !== undefined || p.questionToken !== undefined || p.dotDotDotToken !== undefined,
    rest: p.dotDotDotToken !== undefined,
  };
}

/** Overload signatures (declarations without a body) where there are some, else the implementation. */
function callable(decls: readonly ts.SignatureDeclaration[], sf: ts.SourceFile): Parameter[][] {
  const overloads = decls.filter((d) => !(d as ts.FunctionLikeDeclaration).body);
  return (overloads.length > 0 ? overloads : decls).map((d) => d.parameters.map((p) => parameterOf(p, sf)));
}

/** The exported classes and functions of one TypeScript source, by key. */
export function declarationsOf(file: string, source: string): Map<string, Declared> {
  const sf = ts.createSourceFile(file, source, ts.ScriptTarget.Latest, true);
  const at = (node: ts.Node) => `${file}:${sf.getLineAndCharacterOfPosition(node.getStart(sf)).line + 1}`;
  const out = new Map<string, Declared>();
  const functions = new Map<string, ts.FunctionDeclaration[]>();
  for (const statement of sf.statements) {
    if (!hasModifier(statement, ts.SyntaxKind.ExportKeyword)) continue;
    if (ts.isFunctionDeclaration(statement) && statement.name) {
      functions.set(statement.name.text, [...(functions.get(statement.name.text) ?? []), statement]);
    }
    if (!ts.isClassDeclaration(statement) || !statement.name) continue;
    const cls = statement.name.text;
    const methods = new Map<string, ts.MethodDeclaration[]>();
    for (const member of statement.members) {
      if (isHidden(member)) continue;
      if (ts.isConstructorDeclaration(member)) {
        const previous = out.get(`${cls}.constructor`);
        out.set(`${cls}.constructor`, { key: `${cls}.constructor`, kind: 'constructor', isStatic: false, signatures: [...(previous?.signatures ?? []), ...callable([member], sf)], at: previous?.at ?? at(member) });
        for (const p of member.parameters) {
          if (ts.isIdentifier(p.name) && ts.canHaveModifiers(p) && (ts.getModifiers(p) ?? []).length > 0 && !isHidden(p)) {
            out.set(`${cls}.${p.name.text}`, { key: `${cls}.${p.name.text}`, kind: 'property', isStatic: false, signatures: [], at: at(p) });
          }
        }
      } else if (ts.isMethodDeclaration(member) && ts.isIdentifier(member.name)) {
        methods.set(member.name.text, [...(methods.get(member.name.text) ?? []), member]);
      } else if ((ts.isPropertyDeclaration(member) || ts.isGetAccessorDeclaration(member)) && ts.isIdentifier(member.name)) {
        const isStatic = hasModifier(member, ts.SyntaxKind.StaticKeyword);
        out.set(`${cls}.${member.name.text}`, { key: `${cls}.${member.name.text}`, kind: 'property', isStatic, signatures: [], at: at(member) });
      }
    }
    for (const [name, decls] of methods) {
      out.set(`${cls}.${name}`, { key: `${cls}.${name}`, kind: 'method', isStatic: hasModifier(decls[0]!, ts.SyntaxKind.StaticKeyword), signatures: callable(decls, sf), at: at(decls[0]!) });
    }
  }
  for (const [name, decls] of functions) {
    out.set(name, { key: name, kind: 'function', isStatic: false, signatures: callable(decls, sf), at: at(decls[0]!) });
  }
  return out;
}

/** A parameter list as the code writes it: `gl, angleDeg, x, y, z`, `r, g, b, a = 1`. */
export function showParameters(params: readonly Parameter[]): string {
  return params.map((p) => `${p.rest ? '...' : ''}${p.name}${p.initializer !== undefined ? ` = ${p.initializer}` : ''}`).join(', ');
}
